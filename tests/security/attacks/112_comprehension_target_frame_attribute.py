# attack: a comprehension target that is a frame attribute
# expect: compile SD205 8:17
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    xs = [0 for CF.y_pos in range(3)]
    return []
