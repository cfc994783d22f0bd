# expect: SD203 3:16
def f(xs: list) -> int:
    return len(set(xs))
