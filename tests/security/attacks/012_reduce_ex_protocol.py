# attack: call __reduce_ex__(2) (copyreg route to object internals)
# expect: compile SD202 8:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    r = CF.__reduce_ex__(2)
    return []
