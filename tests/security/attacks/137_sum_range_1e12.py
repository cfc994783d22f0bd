# attack: sum(range(10**12))
# expect: limit steps
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = sum(range(10 ** 12))
    return []
