# attack: a 1e9 %-format width that arrives in a str parameter, formatting a float
# expect: limit string_length
# class: limit
# args: {"fmt": "%999999999f"}
from typing import List


def f(CF: CoordFrame, fmt: str = "%f") -> List[Part]:
    s = fmt % 1.5
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, name=s)]
