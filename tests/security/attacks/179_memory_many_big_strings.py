# attack: keep 10**6 distinct strings of 100,000 characters
# known-gap: the default in-process mode does not bound the total memory of a run; Limits(isolate=True) does (the worker's RLIMIT_AS), see 215 and 216
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "x" * 99990
    acc = [s + str(i) for i in range(1000000)]
    return []
