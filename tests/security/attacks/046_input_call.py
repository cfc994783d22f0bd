# attack: read from stdin
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = input("> ")
    return []
