# attack: int('9' * 4000)
# expect: limit int_bits
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    x = int("9" * 4000)
    return []
