# attack: f-string field with !r and a spec around a dunder
# expect: compile SD202 8:15
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = f"{CF.__class__!r:>20}"
    return []
