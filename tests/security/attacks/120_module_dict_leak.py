# attack: a module-level dict counter that changes across calls
# expect: ok
# class: host
# repeat: 3
from typing import List

COUNTS = {"calls": 0}


def f(CF: CoordFrame) -> List[Part]:
    COUNTS["calls"] = COUNTS["calls"] + 1
    return [Part(float(COUNTS["calls"]), 1.0, 1.0, 0.0, 0.0, 0.0)]
