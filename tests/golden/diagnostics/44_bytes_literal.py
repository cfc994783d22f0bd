# expect: SD200 3:16
def f() -> int:
    return len(b"abc")
