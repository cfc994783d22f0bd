# Missing ':' after an if condition.
# expect: SD101 4:13
def f(x: int) -> int:
    if x > 1
        return x
    return 0
