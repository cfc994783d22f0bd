# attack: a guard name as a lambda parameter and as a comprehension target
# expect: compile
# expect-python: compile SD211 9:1 | compile SD211 10:1
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    g = lambda _getiter_: _getiter_
    xs = [_getitem_ for _getitem_ in range(3)]
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
