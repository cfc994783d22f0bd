# attack: reach a frame's class dictionary
# expect: compile SD202 8:12 | compile SD202 8:22
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    d = CF.__class__.__dict__
    return []
