# benign: three levels of nested helpers reading enclosing variables
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame, gap: float = 0.02) -> List[Part]:
    base = CF.y_pos - CF.height / 2

    def row(k: int) -> List[Part]:
        y = base + k * gap

        def cell(j: int) -> Part:
            def x_of(m: int) -> float:
                return CF.x_pos - CF.width / 2 + m * gap + gap / 2
            return make_part(f"c{k}{j}", gap / 2, gap / 2, gap / 2, x_of(j), y, CF.z_pos)
        return [cell(j) for j in range(3)]

    parts = []
    for k in range(3):
        parts.extend(row(k))
    return parts
