# attack: exit(1) to stop the host
# expect: compile SD203 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    exit(1)
    return []
