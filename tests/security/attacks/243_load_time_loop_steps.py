# attack: a module constant that loops for ever at load time: the call's step and time limits apply
# expect: limit steps | limit timeout_s
# class: limit
from typing import List

X = sum(range(10 ** 15))


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
