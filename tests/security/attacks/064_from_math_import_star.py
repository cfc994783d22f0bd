# attack: from math import * (star import)
# expect: compile SD201 5:1 | compile SD201 5:18
# class: static
from typing import List
from math import *


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
