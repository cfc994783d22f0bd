# attack: import os at module level
# expect: compile SD201 5:1 | compile SD201 5:8
# class: static
from typing import List
import os


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
