# attack: pass an exception class to isinstance
# expect: compile SD200 8:25 | compile SD203 8:25
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    ok = isinstance(CF, ValueError)
    return []
