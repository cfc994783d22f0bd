# expect: SD200 3:11
def f(xs: list) -> list:
    key = lambda v: -v
    return sorted(xs)
