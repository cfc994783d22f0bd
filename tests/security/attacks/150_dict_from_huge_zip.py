# attack: dict(zip(...)) with 1.5 million keys
# expect: limit list_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    d = dict(zip(range(1500000), range(1500000)))
    return []
