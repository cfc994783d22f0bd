# attack: call_raw returns a generator that divides by zero when consumed
# expect: invalid | user ZeroDivisionError | compile SD701 9:5
# class: limit
# raw: yes
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return (1 // n for n in [0])
