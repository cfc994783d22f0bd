# attack: read __file__ inside a function
# expect: compile SD202 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    n = __file__
    return []
