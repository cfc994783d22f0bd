# attack: raise SystemExit to stop the host
# expect: compile SD200 8:11
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    raise SystemExit(0)
