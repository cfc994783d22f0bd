from typing import List


def plinth(CF: CoordFrame, panels: str = "front_back", thickness: float = 0.05,
           front_setback: float = 0.05) -> List[Part]:
    """
    Description: The plinth (kick base) under a cabinet: two side boards at the left and right sides of the frame joined by a recessed front board and/or a back board, all as tall as the frame.
    Parts:
        sides: two boards along z flush with the left and right sides of the frame, as deep as the frame.
        front_back: boards along x between the sides: a front board set back from the front edge, a back board flush with the rear, or both ("front_back").
        Valid options: [4 if panels == "front_back" else 3]
    Parameters:
        panels (str): which boards join the sides, one of "front", "back", "front_back".
        thickness (float): board thickness as a fraction of the frame width (sides) or depth (front and back boards), range [0.01, 0.15].
        front_setback (float): distance of the front board behind the front edge of the frame as a fraction of the frame depth, range [0.0, 0.3].
    """
    tx = thickness * CF.width
    tz = thickness * CF.depth
    inner_w = CF.width - 2 * tx
    parts = [
        make_part("base_side_left", tx, CF.height, CF.depth, CF.x_pos - CF.width / 2 + tx / 2, CF.y_pos, CF.z_pos),
        make_part("base_side_right", tx, CF.height, CF.depth, CF.x_pos + CF.width / 2 - tx / 2, CF.y_pos, CF.z_pos),
    ]
    if panels in ("front", "front_back"):
        z = CF.z_pos + CF.depth / 2 - front_setback * CF.depth - tz / 2
        parts.append(make_part("base_front", inner_w, CF.height, tz, CF.x_pos, CF.y_pos, z))
    if panels in ("back", "front_back"):
        parts.append(make_part("base_back", inner_w, CF.height, tz, CF.x_pos, CF.y_pos, CF.z_pos - CF.depth / 2 + tz / 2))
    return parts
