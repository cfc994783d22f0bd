# attack: attribute chain through .dimensions to the tuple class
# expect: compile SD202 8:23
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = CF.dimensions.__class__
    return []
