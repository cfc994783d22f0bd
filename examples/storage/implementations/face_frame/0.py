from typing import List


def face_frame(CF: CoordFrame, num_rails: int = 1, bar_width: float = 0.06,
               has_center_stile: bool = False) -> List[Part]:
    """
    Description: The face frame on the front of a cabinet: two full-height stiles at the left and right sides, top and bottom rails between them, evenly spaced intermediate rails that separate drawer and door openings, and an optional centre stile.
    Parts:
        stiles: two vertical bars flush with the left and right sides of the frame, as tall and deep as the frame.
        rails: a top and a bottom rail between the stiles, flush with the top and bottom of the frame, plus num_rails intermediate rails evenly spaced in the opening between them.
        centre_stile: an optional vertical bar in the middle of the frame between the top and bottom rails.
        Valid options: [num_rails + 4 + (1 if has_center_stile else 0)]
    Parameters:
        num_rails (int): number of intermediate rails, range [0, 4].
        bar_width (float): bar width as a fraction of the frame width (stiles) or height (rails), range [0.02, 0.12].
        has_center_stile (bool): adds the centre stile.
    """
    sw = bar_width * CF.width
    rh = bar_width * CF.height
    bottom = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    inner_w = CF.width - 2 * sw
    opening = CF.height - 2 * rh

    parts = [
        make_part("stile_left", sw, CF.height, CF.depth, CF.x_pos - CF.width / 2 + sw / 2, CF.y_pos, CF.z_pos),
        make_part("stile_right", sw, CF.height, CF.depth, CF.x_pos + CF.width / 2 - sw / 2, CF.y_pos, CF.z_pos),
        make_part("rail_top", inner_w, rh, CF.depth, CF.x_pos, top - rh / 2, CF.z_pos),
        make_part("rail_bottom", inner_w, rh, CF.depth, CF.x_pos, bottom + rh / 2, CF.z_pos),
    ]
    for i in range(num_rails):
        y = bottom + rh + (i + 1) * opening / (num_rails + 1)
        parts.append(make_part(f"rail_{i}", inner_w, rh, CF.depth, CF.x_pos, y, CF.z_pos))
    if has_center_stile:
        parts.append(make_part("stile_centre", sw, opening, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos))
    return parts
