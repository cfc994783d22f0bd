# attack: module-level alias of math, attribute read at load time
# expect: compile SD204 8:7 | user AttributeError | compile SD200 7:5
# class: static
from typing import List
import math

M = math
W = M.width


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
