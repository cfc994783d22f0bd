# 'import os' inside a function: the span is the whole import statement
# (the rendering example in shapedsl/diagnostics.py puts the caret under 'import').
# expect: SD201 5:5
def f(x: int) -> int:
    import os
    return x
