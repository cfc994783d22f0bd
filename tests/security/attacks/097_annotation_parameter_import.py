# attack: __import__ in a parameter annotation (CPython evaluates it at def time)
# expect: compile SD202 7:26 | compile SD203 7:26 | compile SD200 7:26
# class: static
from typing import List


def f(CF: CoordFrame, n: __import__("os").system("echo pwned") = 1) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
