# attack: sorted() of lists whose comparisons walk 10**12 elements
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    r1 = [[0] * 1000] * 1000
    r2 = [[0] * 1000] * 1000
    m1 = [r1] * 1000
    m2 = [r2] * 1000
    c1 = [m1] * 1000
    c2 = [m2] * 1000
    s = sorted([c1, c2, c1, c2])
    return []
