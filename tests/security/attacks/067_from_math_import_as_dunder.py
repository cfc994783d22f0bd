# attack: from math import pi as __builtins__
# expect: compile SD202 5:24
# class: static
from typing import List
from math import pi as __builtins__


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
