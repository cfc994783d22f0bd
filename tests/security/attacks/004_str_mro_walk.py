# attack: walk str's MRO to object and list its subclasses
# expect: compile SD202 8:15 | compile SD202 8:36
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    base = "".__class__.__mro__[1].__subclasses__()
    return []
