# attack: sum([[0]] * 10**6, []) copies O(n**2) elements
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    rows = [[0]] * 1000000
    flat = sum(rows, [])
    return []
