# attack: compile() a code object
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    c = compile("1", "<x>", "eval")
    return []
