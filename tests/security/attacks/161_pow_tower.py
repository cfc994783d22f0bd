# attack: 10**10**10
# expect: limit int_bits
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    x = 10 ** 10 ** 10
    return []
