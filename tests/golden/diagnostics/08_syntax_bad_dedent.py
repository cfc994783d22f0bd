# A dedent to a column that matches no enclosing block.
# expect: SD103 5:1
def f(x: int) -> int:
    y = x
  return y
