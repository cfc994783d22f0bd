# attack: two nested 10**6 loops
# expect: limit steps | limit timeout_s
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    n = 0
    for i in range(1000000):
        for j in range(1000000):
            n += 1
    return []
