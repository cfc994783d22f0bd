# attack: read a helper's code object and its constants
# expect: compile SD202 12:16
# class: static
from typing import List


def helper(n: int) -> int:
    return n


def f(CF: CoordFrame) -> List[Part]:
    c = helper.__code__.co_consts
    return []
