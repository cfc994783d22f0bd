# A class that is not a copied preamble class.
# expect: SD200 3:1
class Leg:
    width = 0.1


def f(x: int) -> int:
    return x
