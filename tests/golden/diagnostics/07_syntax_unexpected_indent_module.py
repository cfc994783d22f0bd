# An indented statement at module level.
# expect: SD103 4:1
X = 1
    Y = 2
