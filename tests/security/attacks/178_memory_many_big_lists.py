# attack: keep 2000 fresh lists of 10**6 elements (16 GB)
# expect: limit memory_cells
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    acc = []
    for i in range(2000):
        acc.append([0] * 1000000)
    return []
