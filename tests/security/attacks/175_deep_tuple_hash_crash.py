# attack: hash a 400,000-deep nested tuple (C recursion in tuple hashing)
# expect: limit
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = ()
    for i in range(400000):
        t = (t,)
    d = {t: 1}
    return []
