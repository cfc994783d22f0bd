# attack: hash a 10**12-leaf aliased nested tuple as a dict key
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = ((0,) * 1000,) * 1000
    u = (t,) * 1000
    v = (u,) * 1000
    d = {v: 1}
    return []
