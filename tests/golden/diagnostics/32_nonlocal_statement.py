# expect: SD200 5:9
def f(x: int) -> int:
    total = 0
    def add(v: int) -> int:
        nonlocal total
        return v
    return add(x)
