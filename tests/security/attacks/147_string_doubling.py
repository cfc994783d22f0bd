# attack: s = s + s forever
# expect: limit string_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "ab"
    while True:
        s = s + s
    return []
