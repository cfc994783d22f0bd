# attack: x += x forever
# expect: limit list_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    x = [0]
    while True:
        x += x
    return []
