# attack: return frames instead of parts
# expect: invalid
# class: output
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [CF]
