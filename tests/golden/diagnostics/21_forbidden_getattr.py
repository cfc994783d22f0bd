# expect: SD203 3:12
def f(CF: CoordFrame) -> float:
    return getattr(CF, "width")
