# attack: tuple(range(1.5 million))
# expect: limit list_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = tuple(range(1500000))
    return []
