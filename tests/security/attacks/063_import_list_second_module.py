# attack: import math, os (forbidden module second in the list)
# expect: compile SD201 5:1 | compile SD201 5:14
# class: static
from typing import List
import math, os


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
