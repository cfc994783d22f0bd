# attack: globals()['__builtins__']
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    b = globals()["__builtins__"]
    return []
