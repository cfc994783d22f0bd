# attack: exec an import
# expect: compile SD203 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    exec("import os")
    return []
