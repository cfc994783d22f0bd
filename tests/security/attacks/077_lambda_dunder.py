# attack: a lambda that reaches __class__
# expect: compile SD200 8:9 | compile SD202 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    k = lambda p: p.__class__
    return []
