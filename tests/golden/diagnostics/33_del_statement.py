# expect: SD200 4:5
def f(xs: list) -> list:
    ys = list(xs)
    del ys[0]
    return ys
