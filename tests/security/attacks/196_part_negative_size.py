# attack: a part of negative height
# expect: invalid | compile SD708 9:36
# class: output
# message: slab
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [make_part("slab", 1.0, -0.5, 1.0, 0.0, 0.0, 0.0)]
