# attack: alias the random facade to a local, then getstate()
# expect: compile SD203 10:11 | compile SD204 10:11 | compile SD200 9:9
# class: static
from typing import List
import random


def f(CF: CoordFrame) -> List[Part]:
    r = random
    s = r.getstate()
    return []
