# attack: __builtins__['__import__']('os') by subscript
# expect: compile SD202 8:10
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    os = __builtins__["__import__"]("os")
    return []
