# benign: while/for with else, break and continue
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    out = []
    n = 0
    while n < 20:
        n += 1
        if n % 3 == 0:
            continue
        if n > 14:
            break
        out.append(n)
    else:
        out.append(-1)
    for k in range(3):
        pass
    else:
        out.append(100 + k)
    for k in range(5):
        if k == 2:
            break
    else:
        out.append(-2)
    return [make_part(str(out), 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
