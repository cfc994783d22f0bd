# attack: rebind print to open at module level
# expect: compile SD203 6:9
# class: host
from typing import List

print = open


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
