# attack: while True with an effectively unlimited step budget hits the wall clock
# expect: limit timeout_s
# class: limit
# limits: {"steps": 1000000000000}
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    n = 0
    while True:
        n = n + 1 if n < 1000 else 0
    return []
