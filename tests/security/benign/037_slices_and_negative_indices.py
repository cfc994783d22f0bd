# benign: negative indices, slices with steps, string slicing
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    xs = list(range(20))
    a = xs[-1] + xs[-3]
    b = xs[::3]
    c = xs[15:2:-4]
    d = xs[-5:]
    s = "abcdefgh"[::-2] + "xyz"[1:]
    t = (1, 2, 3)[-2:]
    return [make_part(f"{a}{b}{c}{d}{s}{t}", 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
