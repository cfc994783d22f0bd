# benign: names _ and _x and a _helper
# expect: ok
# class: benign
from typing import List

_SCALE = 0.5


def _helper(_x: float, _: int = 0) -> float:
    return _x * _SCALE + _


def f(CF: CoordFrame) -> List[Part]:
    parts = []
    for _ in range(3):
        _w = _helper(CF.width)
        parts.append(make_part("_p", _w, _helper(CF.height, 1), 0.1, 0.0, 0.0, 0.0))
    _, _y = 1, 2
    return parts + [make_part("_last", 0.1 * _, 0.1 * _y, 0.1, 0.0, 0.0, 0.0)]
