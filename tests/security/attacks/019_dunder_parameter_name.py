# attack: declare a parameter with a dunder-like name
# expect: compile SD202 7:12
# class: static
from typing import List


def helper(__x: int) -> int:
    return __x


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
