# attack: a for-loop target that is a frame attribute
# expect: compile SD205 8:9
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    for CF.x_pos in range(3):
        pass
    return []
