# attack: join 1000 copies of a 1000-char string
# expect: limit string_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "a" * 1000
    t = ",".join([s] * 1000)
    return []
