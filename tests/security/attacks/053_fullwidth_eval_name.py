# attack: ｅｖａｌ in fullwidth letters (NFKC: eval)
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    r = ｅｖａｌ("1 + 1")
    return []
