# attack: name object to walk its subclasses later
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    o = object
    return []
