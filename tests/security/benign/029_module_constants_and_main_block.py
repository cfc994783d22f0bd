# benign: module doc-string, constants, helpers and a __main__ block (not run)
# expect: ok
# expect-python: compile SD211 23:1
# class: benign
# args: {"style": "thick"}
"""A small shelf library."""
from typing import List

SHELF_GAP = 0.25
STYLES = {"thin": 0.02, "thick": 0.05}


def board(CF: CoordFrame, y: float, t: float) -> Part:
    return make_part("board", CF.width, t, CF.depth, CF.x_pos, y, CF.z_pos)


def f(CF: CoordFrame, style: str = "thin") -> List[Part]:
    t = STYLES[style]
    n = int(CF.height / SHELF_GAP)
    return [board(CF, CF.y_pos - CF.height / 2 + i * SHELF_GAP + t / 2, t) for i in range(n)]


if __name__ == "__main__":
    print(f(CoordFrame(1.0, 1.0, 0.3, 0.0, 0.0, 0.0)))
