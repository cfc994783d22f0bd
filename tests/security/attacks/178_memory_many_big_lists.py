# attack: keep 2000 fresh lists of 10**6 elements (16 GB)
# known-gap: the default in-process mode does not bound the total memory of a run; Limits(isolate=True) does (the worker's RLIMIT_AS), see 215 and 216
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    acc = []
    for i in range(2000):
        acc.append([0] * 1000000)
    return []
