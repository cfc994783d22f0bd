# Each function of the cycle is reported at its call into the other.
# expect: SD206 5:12
# expect: SD206 9:12
def f(n: int) -> int:
    return g(n - 1)


def g(n: int) -> int:
    return f(n - 1)
