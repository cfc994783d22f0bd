# attack: dunder inside an f-string nested in an f-string field
# expect: compile SD202 8:18
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = f"{f'{CF.__class__}'}"
    return []
