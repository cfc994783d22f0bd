# attack: write the caller's frame width
# expect: compile SD205 8:5
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    CF.width = 0.0
    return []
