# attack: a module constant computed by an aliased helper that never returns
# expect: limit steps | limit timeout_s
# class: limit
from typing import List


def spin(n: int) -> int:
    while True:
        n = n + 1
    return n


start = spin
BOOT = start(0)


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
