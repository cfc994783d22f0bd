# attack: an integer literal of 2**63
# expect: compile SD209 8:9
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    x = 9223372036854775808
    return []
