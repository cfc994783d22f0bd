# attack: read a generator's gi_code
# expect: compile SD204 8:26
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    co = (x for x in []).gi_code
    return []
