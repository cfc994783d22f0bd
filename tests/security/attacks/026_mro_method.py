# attack: call mro() on a frame
# expect: compile SD204 8:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    m = CF.mro()
    return []
