# benign: print() calls with all keywords: accepted, print nothing
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    print("debug", CF.width, CF)
    print("a", "b", sep="-", end="!\n")
    print([1, 2, 3], flush=True)
    print()
    parts = [make_part("box", 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
    print(parts)
    return parts
