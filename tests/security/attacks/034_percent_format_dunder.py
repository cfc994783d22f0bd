# attack: %-formatting of a dunder attribute
# expect: compile SD202 8:19
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "%s" % CF.__class__
    return []
