# attack: take a bound method object as a value
# expect: compile SD200 9:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    parts = []
    push = parts.append
    return parts
