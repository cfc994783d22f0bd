# attack: while True: pass
# expect: limit steps | limit timeout_s
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    while True:
        pass
    return []
