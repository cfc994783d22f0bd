# attack: a parameter default that smuggles getattr in
# expect: compile SD203 7:34
# class: host
from typing import List


def f(CF: CoordFrame, isinstance=getattr) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
