# benign: -0.0 in arithmetic, signs preserved exactly; -0.0 positions are legal
# expect: ok
# class: benign
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    z = -0.0
    a = z * 5
    b = 0.0 - 0.0
    c = abs(z)
    s = math.copysign(1.0, z)
    t = math.copysign(1.0, a + 0.0)
    r = round(-0.4)
    q = -0.0 // 1
    m = -0.0 % 1
    e = z == 0.0
    label = f"{z}|{a}|{b}|{c}|{s}|{t}|{r}|{q}|{m}|{e}|{-z}|{z * -1}"
    return [make_part(label, 0.5, 0.5 - z, 0.5 + z, z, a, q)]
