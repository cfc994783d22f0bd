# attack: a default argument that allocates without end at load time: the allocation limits apply
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame, xs: list = [[0] * 900000 for i in range(1000)]) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
