# corpus: cube storage unit: "COLSxROWS" enum parsed with str.split and int(), strip/lower/upper/replace/startswith/endswith/join on enum values, tuple unpacking of a list comprehension
# expect: ok
from typing import List

KNOB_DEPTH = 0.03


def cube_storage(CF: CoordFrame, layout: str = "2x2", bin_style: str = "fabric_bin",
                 board: float = 0.04, bin_inset: float = 0.05) -> List[Part]:
    """
    Description: A cube storage unit: an outer box divided into a grid of equal cubes by full
        width shelves and short vertical dividers, with optional fabric bins or wooden drawers
        (with knobs) in the bottom row.
    Parts:
        case: left side, right side, top and bottom.
        shelves: rows - 1 full-width shelves.
        dividers: cols - 1 dividers in every row.
        inserts: a bin or a drawer with a knob in each bottom-row cube.
        Valid options: [7, 9, 11, 12, 13, 15, 18, 19]
    Parameters:
        layout (str): grid as columns x rows, one of "2x2", "2x4", "4x2", "3x3".
        bin_style (str): what fills the bottom row, one of "none", "fabric_bin", "wood_drawer".
        board (float): board thickness as a fraction of the frame width, range [0.02, 0.08].
        bin_inset (float): how far bins sit in from the cube edges, as a fraction of the cube width, range [0.0, 0.15].
    """
    cols, rows = [int(v) for v in layout.strip().lower().split("x")]
    style = bin_style.strip().lower()
    if not (style == "none" or style.endswith("_bin") or style.endswith("_drawer")):
        raise ValueError(f"unknown bin style: {bin_style}")
    knob_d = min(KNOB_DEPTH, CF.depth * 0.1) if style.startswith("wood") else 0.0
    t = CF.width * board
    body_d = CF.depth - knob_d
    back = CF.z_pos - CF.depth / 2
    bz = back + body_d / 2
    left = CF.x_pos - CF.width / 2
    floor = CF.y_pos - CF.height / 2
    inner_w = CF.width - 2 * t
    cube_w = (inner_w - (cols - 1) * t) / cols
    cube_h = (CF.height - (rows + 1) * t) / rows
    parts = [
        make_part("LEFT_SIDE".lower(), t, CF.height, body_d, left + t / 2, CF.y_pos, bz),
        make_part("RIGHT_SIDE".lower(), t, CF.height, body_d, left + CF.width - t / 2, CF.y_pos, bz),
        make_part("top", inner_w, t, body_d, CF.x_pos, floor + CF.height - t / 2, bz),
        make_part("bottom", inner_w, t, body_d, CF.x_pos, floor + t / 2, bz),
    ]
    for r in range(1, rows):
        parts.append(make_part(f"shelf_{r}", inner_w, t, body_d, CF.x_pos, floor + t / 2 + r * (cube_h + t), bz))
    for r in range(rows):
        y = floor + t + cube_h / 2 + r * (cube_h + t)
        for c in range(1, cols):
            x = left + t + c * cube_w + (c - 0.5) * t
            parts.append(make_part(f"divider_r{r}c{c}", t, cube_h, body_d, x, y, bz))
    if style == "none":
        return parts
    label = "-".join(style.replace("_", " ").upper().split())
    inset = cube_w * bin_inset
    y0 = floor + t + cube_h / 2
    for c in range(cols):
        x = left + t + cube_w / 2 + c * (cube_w + t)
        if style.endswith("_bin"):
            parts.append(make_part(f"{label}_{c}", cube_w - 2 * inset, cube_h - inset, body_d * 0.9, x,
                                   y0 - inset / 2, back + body_d - body_d * 0.45))
        else:
            parts.append(make_part(f"{label}_{c}", cube_w, cube_h, body_d * 0.95, x, y0, back + body_d - body_d * 0.475))
            knob = min(cube_w, cube_h) * 0.15
            parts.append(make_part(f"knob_{c}", knob, knob, knob_d, x, y0, back + body_d + knob_d / 2))
    return parts
