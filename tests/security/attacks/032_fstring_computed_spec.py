# attack: f-string with a computed (nested) format spec
# expect: compile SD200 9:21
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    w = 10
    s = f"{CF.width:{w}}"
    return []
