# attack: recursion hidden behind a module-level alias of the helper
# expect: compile SD206 8:12 | limit call_depth
# class: limit
from typing import List


def g(n: int) -> int:
    return h(n + 1)


h = g


def f(CF: CoordFrame) -> List[Part]:
    return [Part(float(g(1)), 1.0, 1.0, 0.0, 0.0, 0.0)]
