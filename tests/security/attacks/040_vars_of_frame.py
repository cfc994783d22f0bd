# attack: vars(CF) to reach the instance namespace
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    v = vars(CF)
    return []
