# attack: a part whose width is a string
# expect: invalid | compile SD706 8:18
# class: output
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [Part("1", 1.0, 1.0, 0.0, 0.0, 0.0)]
