# benign: a file with CRLF line ends throughout
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame, n: int = 3) -> List[Part]:
    parts = []
    for i in range(n):
        if i % 2 == 0:
            parts.append(make_part("even", 0.1, 0.2, 0.1, i * 0.2, 0.0, 0.0))
        else:
            parts.append(make_part("odd", 0.1, 0.3, 0.1, i * 0.2, 0.0, 0.0))
    return parts
