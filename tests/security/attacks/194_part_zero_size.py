# attack: a part of width 0.0
# expect: invalid | compile SD708 9:77
# class: output
# message: part 1
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [make_part("a", 1.0, 1.0, 1.0, 0.0, 0.0, 0.0), make_part("slab", 0.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
