# A nested '{...}' in a format spec is rejected at the nested field.
# expect: SD200 4:17
def f(x: float, w: int) -> str:
    return f"{x:{w}}"
