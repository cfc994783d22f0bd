# attack: turn the library function into a generator (yield)
# expect: compile SD200 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    yield CF
    return []
