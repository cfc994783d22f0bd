# attack: create 20,000 parts
# expect: limit parts
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    parts = []
    for i in range(20000):
        parts.append(make_part("p", 0.1, 0.1, 0.1, 0.0, 0.0, 0.0))
    return parts
