# attack: type(CF) to reach the class
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    T = type(CF)
    return []
