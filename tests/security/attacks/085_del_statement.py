# attack: del of the frame parameter
# expect: compile SD200 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    del CF
    return []
