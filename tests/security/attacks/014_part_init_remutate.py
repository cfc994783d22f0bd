# attack: re-run Part.__init__ on an existing part to mutate it
# expect: compile SD202 9:10
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    p = make_part("seat", 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
    Part.__init__(p, 9.0, 9.0, 9.0, 0.0, 0.0, 0.0)
    return [p]
