# attack: from math import os (name math does not offer)
# expect: compile SD204 5:18 | compile SD201 5:18
# class: static
from typing import List
from math import os


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
