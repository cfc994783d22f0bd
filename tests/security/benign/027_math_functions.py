# benign: the whitelisted math functions and constants
# expect: ok
# class: benign
from typing import List
import math


def f(CF: CoordFrame) -> List[Part]:
    vals = [math.floor(2.7), math.ceil(-2.2), math.trunc(-3.9), math.hypot(3, 4), math.atan2(1, -1),
            math.sqrt(2), math.sin(math.pi / 6), math.cos(0), math.tan(0.5), math.exp(1), math.log(10),
            math.log10(1000), math.log2(8), math.log1p(0.5), math.expm1(0.1), math.pow(2, 10),
            math.fabs(-1.5), math.radians(180), math.degrees(math.pi), math.copysign(2, -0.0),
            math.fmod(7, 3), math.isclose(0.1 + 0.2, 0.3), math.isfinite(1e308), math.isinf(math.inf),
            math.isnan(math.nan), math.remainder(7, 3), math.fsum([0.1] * 10), math.tau, math.e]
    return [make_part(str(vals), 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
