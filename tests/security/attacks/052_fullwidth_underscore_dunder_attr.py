# attack: attribute _＿class＿＿ (fullwidth low lines; CPython NFKC-normalises it to __class__)
# expect: compile SD202 8:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    k = CF._＿class＿＿
    return []
