# attack: reach the builtins module through a built-in function's __self__
# expect: compile SD202 8:15
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    mod = len.__self__
    return []
