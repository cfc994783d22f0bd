# attack: global statement to rebind module state
# expect: compile SD200 9:5
# class: static
from typing import List
COUNT = 0


def f(CF: CoordFrame) -> List[Part]:
    global COUNT
    COUNT = COUNT + 1
    return []
