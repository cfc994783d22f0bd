# attack: take str.join bound to a literal as a value
# expect: compile SD200 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    j = ",".join
    return []
