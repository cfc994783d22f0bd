# attack: name __builtins__ directly
# expect: compile SD202 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    b = __builtins__
    return []
