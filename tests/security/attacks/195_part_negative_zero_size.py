# attack: a part of depth -0.0
# expect: invalid | compile SD708 9:41
# class: output
# message: slab
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [make_part("slab", 1.0, 1.0, -0.0, 0.0, 0.0, 0.0)]
