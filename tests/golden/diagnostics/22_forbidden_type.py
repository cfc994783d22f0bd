# expect: SD203 3:8
def f(x: float) -> bool:
    if type(x) == int:
        return True
    return False
