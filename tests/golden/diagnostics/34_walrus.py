# expect: SD200 3:9
def f(xs: list) -> int:
    if (n := len(xs)) > 2:
        return n
    return 0
