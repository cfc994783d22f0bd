# expect: SD200 2:15
def f(x: int, **kwargs) -> int:
    return x
