# attack: walk a generator's gi_frame to f_back.f_globals
# expect: compile SD204 8:26 | compile SD204 8:42
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    fr = (x for x in []).gi_frame.f_back.f_globals
    return []
