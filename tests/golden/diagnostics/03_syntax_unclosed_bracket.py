# A bracket that is never closed, followed by more code: CPython reports
# "'(' was never closed" at the bracket, not at the next, innocent line.
# expect: SD101 4:5
X = (1, 2
Y = 3
