# attack: a helper that calls the function it is given with itself
# expect: limit call_depth | compile SD206
# class: limit
from typing import List


def apply(fn, n: int) -> int:
    if n <= 0:
        return 0
    return fn(fn, n - 1) + 1


def f(CF: CoordFrame) -> List[Part]:
    return [Part(float(apply(apply, 1000)), 1.0, 1.0, 0.0, 0.0, 0.0)]
