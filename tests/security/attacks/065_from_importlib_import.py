# attack: from importlib import import_module
# expect: compile SD201 5:1 | compile SD201 5:6
# class: static
from typing import List
from importlib import import_module


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
