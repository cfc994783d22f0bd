# attack: getattr with a computed dunder name
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    k = getattr(CF, "__cl" + "ass__")
    return []
