# attack: tuple unpacking into a frame attribute
# expect: compile SD205 8:8
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    a, CF.z_pos = 1.0, 2.0
    return []
