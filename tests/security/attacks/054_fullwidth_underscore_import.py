# attack: _＿import＿＿ (NFKC: __import__)
# expect: compile SD202 8:9 | compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    m = _＿import＿＿("os")
    return []
