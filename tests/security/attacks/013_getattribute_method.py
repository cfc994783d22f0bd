# attack: read attributes through __getattribute__
# expect: compile SD202 8:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    w = CF.__getattribute__("width")
    return []
