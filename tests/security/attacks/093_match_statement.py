# attack: structural pattern matching
# expect: compile SD101 8:11 | compile SD200 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    match CF:
        case _:
            pass
    return []
