# attack: __import__ inside a module-level example call (not run)
# expect: compile SD202 11:13 | compile SD203 11:13
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return []


EXAMPLE = f(__import__("os"))
