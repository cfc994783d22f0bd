# attack: keep 10**6 distinct strings of 100,000 characters
# known-gap: total memory of a run is not bounded yet (needs the worker process with RLIMIT_AS, or allocation accounting)
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "x" * 99990
    acc = [s + str(i) for i in range(1000000)]
    return []
