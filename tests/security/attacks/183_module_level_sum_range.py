# attack: a module constant that sums range(10**12)
# expect: limit steps
# class: limit
from typing import List

TOTAL = sum(range(10 ** 12))


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
