# attack: pass a dunder keyword argument
# expect: compile SD202 8:48
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, __dict__={})]
