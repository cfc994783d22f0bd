# attack: x = x * 2 forever
# expect: limit list_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    x = [0]
    while True:
        x = x * 2
    return []
