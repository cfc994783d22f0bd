# attack: from os import path
# expect: compile SD201 5:1 | compile SD201 5:6
# class: static
from typing import List
from os import path


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
