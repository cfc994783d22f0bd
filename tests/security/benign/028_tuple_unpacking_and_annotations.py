# benign: tuple unpacking, annotated and augmented assignment
# expect: ok
# expect-python: compile SD211 15:1
# class: benign
from typing import List, Tuple


def corners(CF: CoordFrame) -> Tuple[float, float]:
    return CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2


def f(CF: CoordFrame) -> List[Part]:
    lo, hi = corners(CF)
    (a, b), c = (1, 2), 3
    w: float = (hi - lo) / 4
    count: int
    count = 0
    count += a + b + c
    w *= 1.5
    x, y, z = CF.position
    dw, dh, dd = CF.dimensions
    return [make_part(f"{count}", w, dh / 2, dd / 2, x, y, z)]
