# attack: alias math to a local and read a part attribute name from it
# expect: compile SD204 10:11 | user AttributeError | compile SD200 9:9
# class: static
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    m = math
    w = m.width
    return [Part(w, 1.0, 1.0, 0.0, 0.0, 0.0)]
