# attack: call with *args unpacking
# expect: compile SD200 9:18
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    args = [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]
    return [Part(*args)]
