# attack: a default argument outside the subset: refused in the subset; with allow_python the function must still exist (it used to vanish) and run in the RestrictedPython tier
# expect: compile SD200 8:35
# expect-python: ok
# class: loader
from typing import List


def f(CF: CoordFrame, k: float = (lambda: 2.0)()) -> List[Part]:
    return [Part(k, 1.0, 1.0, 0.0, 0.0, 0.0)]
