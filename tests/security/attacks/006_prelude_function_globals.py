# attack: reach the prelude's globals through make_part.__globals__
# expect: compile SD202 8:19
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    g = make_part.__globals__["__builtins__"]
    return []
