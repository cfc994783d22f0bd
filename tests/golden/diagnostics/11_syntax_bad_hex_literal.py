# '0x' with no digits is a malformed number, not an internal error.
# expect: SD101 3:5
X = 0x
