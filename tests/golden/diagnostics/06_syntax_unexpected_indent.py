# An over-indented line: the error is on that line (line 6), not the one before.
# expect: SD103 5:1
def f(x: int) -> int:
    y = x
        return y
