# attack: n ** 10**18 with n a variable
# expect: limit int_bits
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    n = 2
    x = n ** 10 ** 18
    return []
