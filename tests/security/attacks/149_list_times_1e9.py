# attack: [0] * 10**9
# expect: limit list_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = [0] * 10 ** 9
    return []
