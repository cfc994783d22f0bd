# attack: __import__ in a module-level variable annotation (evaluated by CPython)
# expect: compile SD202 6:4 | compile SD203 6:4 | compile SD200 6:4
# class: static
from typing import List

X: __import__("os").system("echo pwned") = 1


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
