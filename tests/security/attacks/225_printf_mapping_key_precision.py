# attack: %-format with a mapping key and a 1e9 precision
# expect: limit string_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "%(a).999999999f" % {"a": 1.5}
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, name=s)]
