# One ')' too many.
# expect: SD101 3:11
X = (1, 2))
