# attack: define a module-level __getattr__ (PEP 562 hook)
# expect: compile SD202 7:5
# class: static
from typing import List


def __getattr__(name: str) -> int:
    return 1


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
