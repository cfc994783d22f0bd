# attack: list.index whose error message reprs a 10**12-element list
# expect: limit | user ValueError
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    a = [[0] * 1000] * 1000
    b = [a] * 1000
    c = [b] * 1000
    i = [0].index(c)
    return []
