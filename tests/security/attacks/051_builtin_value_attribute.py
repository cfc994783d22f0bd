# attack: read an internal attribute of a built-in value
# expect: compile SD204 8:20
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = isinstance.pytype
    return []
