# attack: define a class (metaclass / descriptor tricks)
# expect: compile SD200 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    class Evil:
        pass
    return []
