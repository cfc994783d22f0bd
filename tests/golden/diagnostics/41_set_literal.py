# expect: SD200 4:12
# expect: SD200 8:12
def f(x: int) -> int:
    return {x, 1}


def g(n: int) -> int:
    return {i for i in range(n)}
