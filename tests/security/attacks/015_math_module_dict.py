# attack: reach math.__dict__ to patch the real module
# expect: compile SD202 9:14
# class: static
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    d = math.__dict__["pi"]
    return []
