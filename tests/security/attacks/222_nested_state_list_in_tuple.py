# attack: a list inside a tuple (module constant and default) and inside a dict value, grown on every call
# expect: ok
# class: host
# repeat: 3
from typing import List

STATE = ([], ((0,), []))
NEST = {"a": ([1],)}


def _grow(acc=([],)):
    acc[0].append(2)
    return len(acc[0])


def f(CF: CoordFrame) -> List[Part]:
    STATE[0].append(1)
    STATE[1][1].append(1)
    NEST["a"][0].append(3)
    n = len(STATE[0]) + len(STATE[1][1]) + _grow() + len(NEST["a"][0])
    return [Part(float(n), 1.0, 1.0, 0.0, 0.0, 0.0)]
