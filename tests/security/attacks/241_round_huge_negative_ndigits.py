# attack: round an int to ndigits = -10**18 (CPython computes 10 ** 10**18), also through a parameter
# expect: ok
# class: limit
# args: {"n": -999999999999999999}
from typing import List


def f(CF: CoordFrame, n: int = -1) -> List[Part]:
    a = round(123456789, -10 ** 18)
    b = round(-987654321, n)
    c = round(12, -1)
    return [Part(1.0 + a + b + c, 1.0, 1.0, 0.0, 0.0, 0.0)]
