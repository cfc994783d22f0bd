# expect: SD202 3:14
def f(x: list) -> int:
    return x.__class__
