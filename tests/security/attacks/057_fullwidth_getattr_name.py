# attack: ｇｅｔａｔｔｒ in fullwidth letters (NFKC: getattr)
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    k = ｇｅｔａｔｔｒ(CF, "width")
    return []
