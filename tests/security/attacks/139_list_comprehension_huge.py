# attack: a 10**7-element list comprehension
# expect: limit steps | limit timeout_s
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = [i for i in range(10 ** 7)]
    return []
