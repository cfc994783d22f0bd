# expect: SD200 2:7
def f(*args) -> int:
    return len(args)
