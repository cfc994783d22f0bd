# attack: a %-format string with a huge width built at run time
# expect: limit string_length
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    fmt = "%" + str(10 ** 9) + "d"
    s = fmt % 1
    return []
