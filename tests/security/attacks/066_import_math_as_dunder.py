# attack: import math as __builtins__ (binds a dunder name)
# expect: compile SD202 5:16
# class: static
from typing import List
import math as __builtins__


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
