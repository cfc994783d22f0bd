# expect: SD301 3:16
def f(x: int) -> int:
    return x + foo
