# attack: assert False with a 10**12-element message
# expect: limit | user AssertionError
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    a = [[0] * 1000] * 1000
    b = [a] * 1000
    c = [b] * 1000
    assert False, c
    return []
