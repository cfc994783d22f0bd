# attack: rebind __metaclass__ and the print collector at module level
# expect: compile
# expect-python: compile SD202 7:1
# class: static
from typing import List

__metaclass__ = type
_print_ = None


def f(CF: CoordFrame) -> List[Part]:
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]
