# attack: random.setstate(random.getstate())
# expect: compile SD203 9:12
# class: static
from typing import List
import random


def f(CF: CoordFrame) -> List[Part]:
    random.setstate(random.getstate())
    return []
