# attack: a dunder expression in a doc-string's Valid options
# expect: compile SD405 | compile SD202 | ok
# class: static
from typing import List


def f(CF: CoordFrame, n: int = 2) -> List[Part]:
    """
    Description: a row of boxes.
    Parts:
        boxes: n boxes.
        Valid options: [().__class__]
    Parameters:
        n (int): number of boxes, range [2, 4].
    """
    return [Part(0.1, 0.1, 0.1, i * 0.2, 0.0, 0.0) for i in range(n)]
