# benign: a module constant named max shadows the built-in
# expect: ok
# class: benign
from typing import List

max = 0.5
round_to = 3


def f(CF: CoordFrame) -> List[Part]:
    w = round(CF.width * max, round_to)
    return [make_part("half", w, 0.1, 0.1, 0.0, 0.0, 0.0)]
