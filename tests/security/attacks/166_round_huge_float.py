# attack: round(1e300)
# expect: limit int_bits
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    x = round(1e300)
    return []
