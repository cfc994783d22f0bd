# benign: built-in and forbidden names used as parameter names
# expect: ok
# class: benign
# args: {"max": 4, "type": "slat"}
from typing import List


def f(CF: CoordFrame, len: float = 0.25, max: int = 3, sum: float = 0.5, min: float = 0.1,
      abs: float = 0.05, type: str = "box", format: str = "plain", input: int = 2,
      open: bool = True, id: int = 7, range: float = 0.2) -> List[Part]:
    parts = []
    i = 0
    while i < max:
        w = CF.width * len + i * abs
        parts.append(make_part(f"{type}-{format}-{i}", w, CF.height * sum, CF.depth * min + id * 0.01,
                               CF.x_pos + i * range, CF.y_pos, CF.z_pos))
        i += 1
    if open:
        parts.append(make_part("lid", CF.width, 0.02 * input, CF.depth, CF.x_pos, CF.y_pos + 0.3, CF.z_pos))
    return parts
