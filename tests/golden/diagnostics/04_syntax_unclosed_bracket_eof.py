# A bracket still open at the end of the file: reported at the bracket, as CPython does.
# expect: SD101 3:5
X = [1, 2,
     3, 4
