# attack: a part whose name is a (mutable, shared) list
# expect: invalid | compile SD706 9:53
# class: output
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    label = [1, 2]
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, name=label)]
