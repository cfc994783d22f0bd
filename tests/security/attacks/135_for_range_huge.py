# attack: for i in range(10**12)
# expect: limit steps | limit timeout_s
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    for i in range(10 ** 12):
        pass
    return []
