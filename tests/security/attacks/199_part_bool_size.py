# attack: a part whose width is True
# expect: invalid
# class: output
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [Part(True, 1.0, 1.0, 0.0, 0.0, 0.0)]
