# expect: SD203 3:12
def f(x: int) -> int:
    return eval("x + 1")
