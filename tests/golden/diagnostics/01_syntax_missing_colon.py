# Missing ':' after a def header: the error is at the end of that line.
# expect: SD101 3:21
def f(x: int) -> int
    return x
