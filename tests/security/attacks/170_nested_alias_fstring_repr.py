# attack: f'{c!r}' of a 10**12-element aliased nested list
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    a = [[0] * 1000] * 1000
    b = [a] * 1000
    c = [b] * 1000
    s = f"{c!r}"
    return []
