# attack: print a 10**12-element aliased nested list (must not stringify it)
# expect: ok
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    a = [[0] * 1000] * 1000
    b = [a] * 1000
    c = [b] * 1000
    print(c, c)
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
