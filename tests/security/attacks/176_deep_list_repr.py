# attack: str() of a 100,000-deep nested list
# expect: limit | user RecursionError
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    L = []
    for i in range(100000):
        L = [L]
    s = str(L)
    return []
