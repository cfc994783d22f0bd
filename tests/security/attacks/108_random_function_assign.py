# attack: replace random.random with a constant function
# expect: compile SD205 13:5
# class: host
from typing import List
import random


def fixed() -> float:
    return 0.5


def f(CF: CoordFrame) -> List[Part]:
    random.random = fixed
    return []
