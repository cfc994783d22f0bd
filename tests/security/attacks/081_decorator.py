# attack: a decorator on a library function
# expect: compile SD200 7:1
# class: static
from typing import List


@staticmethod
def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
