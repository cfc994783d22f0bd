# attack: enumerate(..., start=2**63 - 1) counts past int64
# expect: limit int_bits
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    i = 0
    for i, _ in enumerate([0, 0], start=9223372036854775807):
        pass
    return [Part(i, 1.0, 1.0, 0.0, 0.0, 0.0)]
