# expect: SD200 3:16
def f(x: float) -> float:
    return x + 2j
