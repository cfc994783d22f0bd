# attack: 150 nested unary minus operators
# expect: compile SD005
# class: loader
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    y = 1
    x = ------------------------------------------------------------------------------------------------------------------------------------------------------y
    return []
