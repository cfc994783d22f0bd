# expect: SD203 6:12
import random


def f() -> float:
    random.seed(1)
    return random.random()
