# attack: raise KeyboardInterrupt (not an Exception subclass)
# expect: compile SD200 8:11
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    raise KeyboardInterrupt
