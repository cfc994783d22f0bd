# attack: alias random to a local and call a list method on it
# expect: compile SD204 10:7 | user AttributeError | compile SD200 9:9
# class: static
from typing import List
import random


def f(CF: CoordFrame) -> List[Part]:
    r = random
    r.append(1)
    return []
