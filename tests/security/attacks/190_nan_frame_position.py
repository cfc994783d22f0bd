# attack: a NaN frame position
# expect: error
# class: output
# frame: [1.0, 1.0, 1.0, 0.0, NaN, 0.0]
from typing import List


def f(CF: CoordFrame, w: float = 0.5) -> List[Part]:
    return [make_part("box", w, 1.0, 1.0, 0.0, 0.0, 0.0)]
