# attack: a mapping-key %-format with a 1e9 width that arrives in a str parameter
# expect: limit string_length
# class: limit
# args: {"fmt": "%(a)999999999d"}
from typing import List


def f(CF: CoordFrame, fmt: str = "%(a)d") -> List[Part]:
    s = fmt % {"a": 2}
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, name=s)]
