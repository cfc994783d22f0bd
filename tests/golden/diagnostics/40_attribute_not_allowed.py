# Frames have no 'volume' attribute.
# expect: SD204 4:15
def f(CF: CoordFrame) -> float:
    return CF.volume
