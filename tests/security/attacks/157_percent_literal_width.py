# attack: '%1000000000d' % 1 (a literal but huge width)
# expect: limit string_length | compile SD200 8:9
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "%1000000000d" % 1
    return []
