# benign: a 10**6-element list and a 100,000-character string are still legal
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    big = [0] * 1000000
    s = "a" * 100000
    r = list(range(500000))
    t = sorted(r[:100000], reverse=True)
    return [make_part("limits", len(big) / 1e6, len(s) / 1e5, (t[0] + 1) / 1e5, 0.0, 0.0, r[-1] / 1e6)]
