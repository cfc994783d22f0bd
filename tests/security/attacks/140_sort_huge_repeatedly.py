# attack: sort a 10**6 list over and over
# expect: limit steps | limit timeout_s
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    L = list(range(1000000))
    while True:
        L.sort()
    return []
