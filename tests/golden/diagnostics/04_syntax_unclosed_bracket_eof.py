# A bracket still open at the end of the file.
# expect: SD102 4:10
X = [1, 2,
     3, 4
