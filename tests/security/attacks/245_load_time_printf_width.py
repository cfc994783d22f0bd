# attack: a mapping-key %-format with a huge width in a module constant (load time)
# expect: limit string_length
# class: limit
from typing import List

S = "%(k)999999999d" % {"k": 1}


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
