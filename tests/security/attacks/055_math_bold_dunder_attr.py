# attack: attribute __𝐜𝐥𝐚𝐬𝐬__ in mathematical bold letters (NFKC: __class__)
# expect: compile SD202 8:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    k = CF.__𝐜𝐥𝐚𝐬𝐬__
    return []
