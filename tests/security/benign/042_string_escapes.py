# benign: escapes, named unicode characters and raw strings
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = "tab\there\nnew \u00e9 \N{GREEK SMALL LETTER ALPHA} \x41 \\ \" '"
    r = r"\d+\s*\n"
    b = '''multi
line'''
    return [make_part(s + r + b, 0.1, len(s) / 100, len(r) / 100, 0.0, 0.0, 0.0)]
