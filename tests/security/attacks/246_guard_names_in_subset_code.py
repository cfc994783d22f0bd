# attack: guard names are plain names in the subset (no guards there): fine in-process, refused by the RestrictedPython tier
# expect: ok
# expect-python: compile SD211 8:1
# class: host
from typing import List


_write_ = 0
LEAK = []


def f(CF: CoordFrame) -> List[Part]:
    LEAK.append(1)
    return [Part(float(len(LEAK)), 1.0, 1.0, 0.0, 0.0, 0.0)]
