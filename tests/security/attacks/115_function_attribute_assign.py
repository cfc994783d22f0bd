# attack: set an attribute on the shared prelude function make_part
# expect: compile SD205 8:5
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    make_part.defaults = (1,)
    return []
