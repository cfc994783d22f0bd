# benign: module-level example calls and trailing example comments (SD208)
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame, n: int = 2) -> List[Part]:
    return [make_part("box", 0.1, 0.1, 0.1, i * 0.2, 0.0, 0.0) for i in range(n)]


example = f(CoordFrame(1.0, 1.0, 1.0, 0.0, 0.0, 0.0), n=3)
print(len(example))
# Example output:
# [Part(0.1, 0.1, 0.1, 0.0, 0.0, 0.0, name='box'), ...]
