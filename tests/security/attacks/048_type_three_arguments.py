# attack: type(name, bases, dict) to build a class
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    X = type("X", (), {})
    return []
