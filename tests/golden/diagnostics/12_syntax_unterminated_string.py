# A string literal that is never closed.
# expect: SD101 3:5
X = "abc
