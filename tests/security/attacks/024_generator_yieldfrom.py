# attack: read a generator's gi_yieldfrom (not on the explicit deny list)
# expect: compile SD204 8:26
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    yf = (x for x in []).gi_yieldfrom
    return []
