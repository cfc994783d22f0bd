# expect: SD203 3:5
def f(x: int) -> int:
    exec("y = 1")
    return x
