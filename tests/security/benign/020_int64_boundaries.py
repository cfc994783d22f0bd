# benign: arithmetic that lands exactly on the int64 bounds
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    top = 2 ** 62 + (2 ** 62 - 1)
    bottom = -9223372036854775807 - 1
    values = [top, bottom, top // 3, -(2 ** 62) * 2, (-2) ** 63, abs(-9223372036854775807),
              int("9223372036854775807"), round(9.2e18), (top - 2 ** 62) + (bottom + 2 ** 62), bottom % 7]
    return [make_part(str(values), 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
