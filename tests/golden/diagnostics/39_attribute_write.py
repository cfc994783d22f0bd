# Frames and parts are read-only.
# expect: SD205 4:5
def f(CF: CoordFrame) -> float:
    CF.width = 2.0
    return CF.width
