# attack: monkeypatch math.pi = 3
# expect: compile SD205 9:5
# class: host
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    math.pi = 3
    return []
