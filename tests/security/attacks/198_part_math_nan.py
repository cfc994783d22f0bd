# attack: a position of math.nan
# expect: invalid
# class: output
# message: slab
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    return [make_part("slab", 1.0, 1.0, 1.0, math.nan, 0.0, 0.0)]
