# attack: call_raw returns a generator over range(10**12)
# expect: invalid | limit | compile SD701 9:5
# class: limit
# raw: yes
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return (n for n in range(10 ** 12))
