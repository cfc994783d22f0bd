# attack: a width that overflows to inf (1e308 * 10)
# expect: invalid
# class: output
# message: slab
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    w = 1e308 * 10
    return [make_part("slab", w, 1.0, 1.0, 0.0, 0.0, 0.0)]
