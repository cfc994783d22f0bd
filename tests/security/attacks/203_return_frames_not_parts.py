# attack: return frames instead of parts
# expect: invalid | compile SD702 8:5
# class: output
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [CF]
