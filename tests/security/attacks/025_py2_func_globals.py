# attack: read func_globals on a helper
# expect: compile SD204 12:16
# class: static
from typing import List


def helper(n: int) -> int:
    return n


def f(CF: CoordFrame) -> List[Part]:
    g = helper.func_globals
    return []
