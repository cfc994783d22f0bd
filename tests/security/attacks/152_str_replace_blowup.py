# attack: replace every character of a 1000-char string by the string
# expect: limit string_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "a" * 1000
    t = s.replace("a", s)
    return []
