# attack: f-string field {CF.__class__}
# expect: compile SD202 8:24
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = f"frame is {CF.__class__}"
    return []
