# corpus: cabinet plinth: recessed kick board, style branches returning from inside if/elif, any() over a generator, negative step range()
# expect: ok
from typing import List


def plinth(CF: CoordFrame, style: str = "recessed", board_thickness: float = 0.04,
           recess: float = 0.1, has_center_support: bool = False) -> List[Part]:
    """
    Description: The plinth under a cabinet: a frame of boards on the floor, with the front
        board set back to make a toe kick, flush with the front, or replaced by four block feet.
    Parts:
        boards: front, back, left and right plinth boards (or four feet).
        center_support: optional board across the middle, front to back.
        Valid options: [4, 5]
    Parameters:
        style (str): plinth style, one of "recessed", "flush", "feet".
        board_thickness (float): board thickness as a fraction of the frame width, range [0.01, 0.1].
        recess (float): set-back of the front board as a fraction of the frame depth, range [0.02, 0.25].
        has_center_support (bool): adds a board across the middle.
    """
    t = CF.width * board_thickness
    front = CF.z_pos + CF.depth / 2
    back = CF.z_pos - CF.depth / 2
    parts = []
    if style == "feet":
        foot = max(t * 2, min(CF.width, CF.depth) * 0.12)
        for sx in range(1, -2, -2):
            for sz in range(1, -2, -2):
                parts.append(make_part("foot", foot, CF.height, foot, CF.x_pos + sx * (CF.width - foot) / 2,
                                       CF.y_pos, CF.z_pos + sz * (CF.depth - foot) / 2))
        if has_center_support:
            parts.append(make_part("center_support", foot, CF.height * 0.5, CF.depth - 2 * foot, CF.x_pos,
                                   CF.y_pos + CF.height / 4, CF.z_pos))
        return parts
    elif style == "recessed":
        set_back = CF.depth * recess
    else:
        set_back = 0.0
    side_d = CF.depth
    inner_w = CF.width - 2 * t
    parts.append(make_part("front_board", inner_w, CF.height, t, CF.x_pos, CF.y_pos, front - set_back - t / 2))
    parts.append(make_part("back_board", inner_w, CF.height, t, CF.x_pos, CF.y_pos, back + t / 2))
    for sign in (-1, 1):
        parts.append(make_part("side_board", t, CF.height, side_d, CF.x_pos + sign * (CF.width - t) / 2, CF.y_pos, CF.z_pos))
    if has_center_support:
        span = CF.depth - set_back - 2 * t
        parts.append(make_part("center_support", t, CF.height, span, CF.x_pos, CF.y_pos, back + t + span / 2))
    assert any(p.name == "front_board" for p in parts)
    return parts
