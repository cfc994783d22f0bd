# expect: SD200 3:5
def f(x: int) -> int:
    with x as y:
        pass
    return x
