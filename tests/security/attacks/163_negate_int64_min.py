# attack: -(-2**63) leaves int64
# expect: limit int_bits
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    m = -9223372036854775807 - 1
    x = -m
    return []
