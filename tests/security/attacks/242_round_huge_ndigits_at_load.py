# attack: round(x, -10**18) evaluated at load time: a module constant and a default (isolate=True cannot help, the host loads it)
# expect: ok
# class: limit
from typing import List

X = round(7, -10 ** 18)


def f(CF: CoordFrame, n: int = round(5, -(10 ** 18))) -> List[Part]:
    return [Part(1.0 + X + n, 1.0, 1.0, 0.0, 0.0, 0.0)]
