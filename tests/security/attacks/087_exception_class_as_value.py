# attack: bind an exception class to a variable
# expect: compile SD200 8:9 | compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    e = ValueError
    return []
