# attack: random.seed(1) resets the generator
# expect: compile SD203 9:12
# class: static
from typing import List
import random


def f(CF: CoordFrame) -> List[Part]:
    random.seed(1)
    return []
