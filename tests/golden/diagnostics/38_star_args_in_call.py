# expect: SD200 3:16
def f(xs: list) -> int:
    return max(*xs)
