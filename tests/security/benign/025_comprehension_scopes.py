# benign: comprehension variables shadow outer names without leaking
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    x = 10
    xs = [x * 2 for x in range(3)]
    pairs = [(i, j) for i in range(3) for j in range(i) if j % 2 == 0]
    d = {k: v for k, v in zip("abc", xs)}
    total = sum(v for v in d.values())
    anyp = any(p[0] > 1 for p in pairs)
    allp = all(isinstance(p, tuple) for p in pairs)
    nested = [[y + x for y in range(2)] for x in range(2)]
    return [make_part(f"{x}|{xs}|{pairs}|{d}|{total}|{anyp}|{allp}|{nested}", 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
