# attack: 3037000500 * 3037000500 leaves int64
# expect: limit int_bits
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    x = 3037000500
    y = x * x
    return []
