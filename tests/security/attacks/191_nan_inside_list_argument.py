# attack: a NaN inside a list argument
# expect: error | compile SD705 8:23
# class: output
# args: {"ws": [0.5, NaN]}
from typing import List


def f(CF: CoordFrame, ws: list = None) -> List[Part]:
    return [make_part("box", w, 1.0, 1.0, 0.0, 0.0, 0.0) for w in ws]
