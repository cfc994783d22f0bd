# attack: return one part repeated 20,000 times ([p] * 20000)
# expect: limit parts | invalid
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    p = make_part("p", 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)
    return [p] * 20000
