# attack: keep 10**6 distinct strings of 100,000 characters
# expect: limit memory_cells
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "x" * 99990
    acc = [s + str(i) for i in range(1000000)]
    return []
