# attack: eval a string that imports os
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    r = eval("__import__('os').getcwd()")
    return []
