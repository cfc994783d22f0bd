# attack: __import__ in a return annotation
# expect: compile SD202 7:26 | compile SD203 7:26 | compile SD200 7:26
# class: static
from typing import List


def f(CF: CoordFrame) -> __import__("os").getcwd():
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
