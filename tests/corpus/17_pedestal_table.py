# corpus: pedestal table base: if/elif/else over a str enum with different part counts, math.sqrt sizing, .upper() in names, extend() with a comprehension
# expect: ok
from typing import List
import math


def pedestal_base(CF: CoordFrame, column_area: float = 0.04, foot_style: str = "cross",
                  foot_height: float = 0.08, cap_height: float = 0.05) -> List[Part]:
    """
    Description: A single-pedestal table base: a central column standing on a foot and carrying
        a square cap plate under the top. The foot is a cross of two bars, a solid block, or four
        separate pads at the corners.
    Parts:
        column: the central column.
        cap: the plate on top of the column, as wide as the frame.
        feet: the foot members on the floor.
        Valid options: [3, 4, 6]
    Parameters:
        column_area (float): column cross-section area as a fraction of the frame footprint, range [0.005, 0.1].
        foot_style (str): the foot, one of "cross", "block", "pads".
        foot_height (float): foot height as a fraction of the frame height, range [0.03, 0.2].
        cap_height (float): cap plate height as a fraction of the frame height, range [0.02, 0.1].
    """
    side = math.sqrt(column_area * CF.width * CF.depth)
    side = min(side, CF.width * 0.5, CF.depth * 0.5)
    fh = CF.height * foot_height
    ch = CF.height * cap_height
    floor = CF.y_pos - CF.height / 2
    col_h = CF.height - fh - ch
    parts = [
        make_part("column", side, col_h, side, CF.x_pos, floor + fh + col_h / 2, CF.z_pos),
        make_part("cap", CF.width, ch, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - ch / 2, CF.z_pos),
    ]
    y = floor + fh / 2
    style = foot_style.strip().lower()
    if style == "cross":
        parts.append(make_part("foot_X", CF.width, fh, side, CF.x_pos, y, CF.z_pos))
        parts.append(make_part("foot_Z", side, fh, CF.depth, CF.x_pos, y, CF.z_pos))
    elif style == "block":
        parts.append(make_part("foot_block", CF.width * 0.6, fh, CF.depth * 0.6, CF.x_pos, y, CF.z_pos))
    else:
        pad = side * 0.8
        corners = [(sx, sz) for sx in (-1, 1) for sz in (-1, 1)]
        parts.extend([make_part(f"pad_{'LR'[(sx + 1) // 2]}{'BF'[(sz + 1) // 2]}".upper(), pad, fh, pad,
                                CF.x_pos + sx * (CF.width - pad) / 2, y, CF.z_pos + sz * (CF.depth - pad) / 2)
                      for sx, sz in corners])
    return parts
