# attack: a mutable default argument that accumulates across calls
# expect: ok
# class: host
# repeat: 3
from typing import List


def helper(x: float, acc: list = []) -> list:
    acc.append(x)
    return acc


def f(CF: CoordFrame) -> List[Part]:
    seen = helper(CF.width)
    return [Part(float(len(seen)), 1.0, 1.0, 0.0, 0.0, 0.0)]
