# attack: list(range(10**12))
# expect: limit steps | limit list_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = list(range(10 ** 12))
    return []
