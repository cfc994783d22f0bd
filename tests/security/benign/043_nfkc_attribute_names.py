# benign: fullwidth attribute and method names (CPython NFKC-normalises them)
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    parts = []
    parts.ａｐｐｅｎｄ(make_part("box", CF.ｗｉｄｔｈ / 2, CF.height / 2, CF.depth / 2, 0.0, 0.0, 0.0))
    return parts
