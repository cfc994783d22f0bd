# attack: sorted(range(10**6), key=helper)
# expect: limit steps | limit timeout_s
# class: limit
from typing import List


def neg(v: int) -> int:
    return -v


def f(CF: CoordFrame) -> List[Part]:
    t = sorted(range(1000000), key=neg)
    return []
