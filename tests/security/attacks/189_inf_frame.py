# attack: an infinite frame width
# expect: error
# class: output
# frame: [Infinity, 1.0, 1.0, 0.0, 0.0, 0.0]
from typing import List


def f(CF: CoordFrame, w: float = 0.5) -> List[Part]:
    return [make_part("box", w, 1.0, 1.0, 0.0, 0.0, 0.0)]
