# attack: from random import seed
# expect: compile SD203 5:20
# class: static
from typing import List
from random import seed


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
