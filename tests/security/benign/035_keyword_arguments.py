# benign: keyword arguments to Part, make_part and built-ins
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    p = Part(width=0.1, height=0.2, depth=0.3, x_pos=0.0, y_pos=0.1, z_pos=0.2, name="kw")
    q = make_part(part_name="mp", width=0.2, height=0.1, depth=0.1, x_pos=0.5, y_pos=0.0, z_pos=0.0)
    order = sorted([3, 1, 2], reverse=True)
    low = min([], default=7)
    pairs = list(enumerate(["a", "b"], start=5))
    z = list(zip([1, 2], [3, 4], strict=True))
    return [p, q, make_part(f"{order}{low}{pairs}{z}", 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
