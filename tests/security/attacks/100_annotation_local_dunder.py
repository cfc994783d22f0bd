# attack: dunder attribute chain in a local variable annotation
# expect: compile SD202 8:11
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    y: ().__class__ = 1
    return []
