# attack: setattr on the caller's frame
# expect: compile SD203 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    setattr(CF, "width", 0.0)
    return []
