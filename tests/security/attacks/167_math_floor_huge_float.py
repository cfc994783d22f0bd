# attack: math.floor(1e300)
# expect: limit int_bits
# class: limit
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    x = math.floor(1e300)
    return []
