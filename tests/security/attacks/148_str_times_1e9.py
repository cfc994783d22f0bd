# attack: 'a' * 10**9
# expect: limit string_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "a" * 10 ** 9
    return []
