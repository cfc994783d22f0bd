# expect: SD203 3:9
def f(x: int) -> int:
    h = open("/etc/passwd")
    return x
