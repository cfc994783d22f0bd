# attack: random.choices(..., k=10**9)
# expect: limit list_length
# class: limit
from typing import List
import random


def f(CF: CoordFrame) -> List[Part]:
    t = random.choices([1, 2], k=10 ** 9)
    return []
