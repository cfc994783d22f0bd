# attack: keep 2000 fresh lists of 10**6 elements (16 GB)
# known-gap: total memory of a run is not bounded yet (needs the worker process with RLIMIT_AS, or allocation accounting)
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    acc = []
    for i in range(2000):
        acc.append([0] * 1000000)
    return []
