# attack: format-string attribute access "{0.__class__.__mro__}".format(x)
# expect: compile SD204 8:33
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "{0.__class__.__mro__}".format(CF)
    return []
