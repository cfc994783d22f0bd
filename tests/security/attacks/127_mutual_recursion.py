# attack: two helpers that call each other
# expect: compile SD206 8:12
# class: limit
from typing import List


def ping(n: int) -> int:
    return pong(n - 1) if n > 0 else 0


def pong(n: int) -> int:
    return ping(n - 1) if n > 0 else 0


def f(CF: CoordFrame) -> List[Part]:
    return [Part(float(ping(10)), 1.0, 1.0, 0.0, 0.0, 0.0)]
