from typing import List


def _board(name: str, x0: float, x1: float, z0: float, z1: float, CF: CoordFrame) -> Part:
    return make_part(name, x1 - x0, CF.height, z1 - z0, (x0 + x1) / 2, CF.y_pos, (z0 + z1) / 2)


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
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    z0, z1 = CF.z_pos - CF.depth / 2, CF.z_pos + CF.depth / 2
    tx, tz = thickness * CF.width, thickness * CF.depth
    parts = [_board("side_left", x0, x0 + tx, z0, z1, CF), _board("side_right", x1 - tx, x1, z0, z1, CF)]
    front_face = z1 - front_setback * CF.depth
    if panels != "back":
        parts.append(_board("kick_front", x0 + tx, x1 - tx, front_face - tz, front_face, CF))
    if panels != "front":
        parts.append(_board("kick_back", x0 + tx, x1 - tx, z0, z0 + tz, CF))
    return parts
