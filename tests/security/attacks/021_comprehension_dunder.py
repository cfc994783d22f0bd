# attack: use __class__ inside a comprehension scope
# expect: compile SD202 8:10
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    k = [__class__ for _ in range(1)]
    return []
