# Two expressions with no operator between them.
# expect: SD101 4:18
def f(x: int, y: int) -> int:
    return x * y y
