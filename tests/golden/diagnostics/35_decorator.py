# expect: SD200 6:1
def wrap(g):
    return g


@wrap
def f(x: int) -> int:
    return x
