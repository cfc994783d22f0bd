# attack: import random as r; r.seed(0)
# expect: compile SD203 9:7
# class: static
from typing import List
import random as r


def f(CF: CoordFrame) -> List[Part]:
    r.seed(0)
    return []
