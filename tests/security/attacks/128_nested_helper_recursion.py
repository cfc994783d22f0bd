# attack: a nested helper that recurses
# expect: compile SD206 9:37
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    def fact(n: int) -> int:
        return 1 if n <= 1 else n * fact(n - 1)
    return [Part(float(fact(5)), 1.0, 1.0, 0.0, 0.0, 0.0)]
