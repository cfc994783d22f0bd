# Every bitwise operator is rejected, each at its own expression.
# expect: SD200 8:12
# expect: SD200 12:12
# expect: SD200 16:12
# expect: SD200 20:12
# expect: SD200 24:12
def f_or(a: int) -> int:
    return a | 1


def f_and(a: int) -> int:
    return a & 1


def f_xor(a: int) -> int:
    return a ^ 1


def f_shift(a: int) -> int:
    return a << 1


def f_invert(a: int) -> int:
    return ~a
