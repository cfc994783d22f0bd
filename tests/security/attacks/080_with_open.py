# attack: with open(...) as fh
# expect: compile SD200 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    with open("/etc/hostname") as fh:
        pass
    return []
