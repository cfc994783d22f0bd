# attack: %-formatting with a computed '.*' precision of 10**9
# expect: compile SD200 8:9 | limit string_length | compile SD200 8:16
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "%.*f" % (1000000000, 1.0)
    return []
