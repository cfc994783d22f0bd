# An operator with nothing after it.
# expect: SD101 4:15
def f(x: int) -> int:
    return x +
