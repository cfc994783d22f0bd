# benign: semicolon-separated statements and one-line suites
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    a = 1; b = 2; c = a + b
    if c > 2: d = c * 2; e = d - 1
    else: d = 0; e = 0
    for i in range(3): a += i; b -= i
    while a > 100: a -= 1
    return [make_part(f"{a}{b}{c}{d}{e}", 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
