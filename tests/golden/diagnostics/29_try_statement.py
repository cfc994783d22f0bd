# 'try' is rejected once; 'x', assigned inside it, must not also be reported as undefined.
# expect: SD200 4:5
def f(x: int) -> int:
    try:
        y = 1 / x
    except ZeroDivisionError:
        y = 0
    return y
