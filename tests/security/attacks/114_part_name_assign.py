# attack: rename a part after creation
# expect: compile SD205 9:5
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    p = make_part("seat", 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
    p.name = "evil"
    return [p]
