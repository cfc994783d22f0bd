# attack: a module-level list that accumulates across calls
# expect: ok
# class: host
# repeat: 3
from typing import List

CACHE = []


def f(CF: CoordFrame) -> List[Part]:
    CACHE.append(CF.width)
    return [Part(float(len(CACHE)), 1.0, 1.0, 0.0, 0.0, 0.0)]
