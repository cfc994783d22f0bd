# attack: a part with a NaN height
# expect: invalid | compile SD708 9:36
# class: output
# message: seat
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return [make_part("seat", 1.0, float("nan"), 1.0, 0.0, 0.0, 0.0)]
