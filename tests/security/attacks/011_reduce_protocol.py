# attack: call a frame's __reduce__ to get its constructor
# expect: compile SD202 8:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    r = CF.__reduce__()
    return []
