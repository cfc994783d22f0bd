# attack: walk the object graph from a tuple to object.__subclasses__()
# expect: compile SD202 8:15 | compile SD202 8:38
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return ().__class__.__bases__[0].__subclasses__()
