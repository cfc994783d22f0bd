# expect: SD200 4:9
def f(n: int) -> int:
    for i in range(n):
        yield i
    return 0
