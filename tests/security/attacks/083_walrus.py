# attack: assignment expression
# expect: compile SD200 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    if (n := 5) > 3:
        pass
    return []
