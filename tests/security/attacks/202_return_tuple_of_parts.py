# attack: return a tuple instead of a list
# expect: invalid | compile SD701 8:5
# class: output
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return (Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0),)
