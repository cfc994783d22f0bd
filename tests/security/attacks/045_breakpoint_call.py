# attack: start the debugger
# expect: compile SD203 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    breakpoint()
    return []
