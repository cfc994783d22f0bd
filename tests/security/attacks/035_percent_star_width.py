# attack: %-formatting with a computed '*' width of 10**9
# expect: compile SD200 8:9 | limit string_length | compile SD200 8:15
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "%*d" % (1000000000, 7)
    return []
