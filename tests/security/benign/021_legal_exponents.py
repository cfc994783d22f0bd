# benign: exponents that CPython computes instantly and fit int64
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    n = 2
    values = [n ** 62, 10 ** 18, (-2) ** 63, 2 ** -3, 1 ** 10 ** 18, 0 ** 0, (-1) ** (10 ** 18 + 1),
              2.0 ** 0.5, 4 ** 0.5, 0 ** 10 ** 18, 1.5 ** 100, n ** -1]
    return [make_part(str(values), 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
