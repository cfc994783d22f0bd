# attack: %-format whose mapping key holds brackets, then a 1e9 width
# expect: limit string_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "%((a)b)999999999s" % {"(a)b": "x"}
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, name=s)]
