# attack: a library function that calls itself
# expect: compile SD206 8:12
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return f(CF)
