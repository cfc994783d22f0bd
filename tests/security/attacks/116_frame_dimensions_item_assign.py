# attack: item assignment into the frame's dimensions tuple
# expect: user TypeError
# class: host
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    CF.dimensions[0] = 5.0
    return []
