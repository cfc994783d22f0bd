# expect: SD204 6:17
import math


def f(x: float) -> float:
    return math.nonexistent(x)
