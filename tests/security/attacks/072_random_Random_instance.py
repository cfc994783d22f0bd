# attack: random.Random(0): a private generator object
# expect: compile SD203 9:16
# class: static
from typing import List
import random


def f(CF: CoordFrame) -> List[Part]:
    r = random.Random(0)
    return []
