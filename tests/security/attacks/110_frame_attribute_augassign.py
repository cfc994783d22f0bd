# attack: augmented assignment to a frame attribute
# expect: compile SD205 8:5
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    CF.width += 1.0
    return []
