# expect: SD202 3:12
def f(x: int) -> int:
    return __builtins__
