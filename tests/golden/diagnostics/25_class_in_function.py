# expect: SD200 3:5
def f(x: int) -> int:
    class Box:
        pass
    return x
