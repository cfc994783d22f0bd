# attack: two module constants that share one list: a call grows it through one; aliasing must hold and no call may see another's growth
# expect: ok
# class: host
# repeat: 3
from typing import List

SHARED = [0]
VIEW = (SHARED, (SHARED,))


def f(CF: CoordFrame) -> List[Part]:
    VIEW[1][0].append(1)
    same = 1.0 if len(VIEW[0]) == len(SHARED) else 100.0     # grown through VIEW[1][0]: one list
    return [Part(float(len(SHARED)) + same, 1.0, 1.0, 0.0, 0.0, 0.0)]
