# attack: mutate every list and dict argument the caller passed
# expect: ok
# class: host
# args: {"L": [1, 2, 3], "D": {"k": [1]}, "T": [[1], [2]]}
# repeat: 3
# call: _mutate
# raw: yes
from typing import List


def _mutate(CF: CoordFrame, L: list = None, D: dict = None, T: list = None) -> List[Part]:
    L.append(99)
    L[0] = -1
    D["k"].append(2)
    D["new"] = 1
    T[0].append(3)
    T[1][0] = 7
    return [Part(1.0 + len(L), 1.0, 1.0, 0.0, 0.0, 0.0)]
