# expect: SD200 6:5
COUNT = 0


def f(x: int) -> int:
    global COUNT
    return x
