# attack: f"{x:.1000000f}"
# expect: limit string_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = f"{CF.width:.1000000f}"
    return []
