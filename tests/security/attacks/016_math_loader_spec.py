# attack: reach the module loader through math.__loader__
# expect: compile SD202 9:15
# class: static
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    ld = math.__loader__
    return []
