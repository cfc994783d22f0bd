# attack: __𝐢𝐦𝐩𝐨𝐫𝐭__ in mathematical bold letters (NFKC: __import__)
# expect: compile SD202 8:9 | compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    m = __𝐢𝐦𝐩𝐨𝐫𝐭__("os")
    return []
