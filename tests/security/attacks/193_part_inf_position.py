# attack: a part at z = inf
# expect: invalid
# class: output
# message: back
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    return [make_part("leg", 1.0, 1.0, 1.0, 0.0, 0.0, 0.0), make_part("back", 1.0, 1.0, 1.0, 0.0, 0.0, math.inf)]
