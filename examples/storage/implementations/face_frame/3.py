from typing import List


def _bar(name: str, x0: float, x1: float, y0: float, y1: float, CF: CoordFrame) -> Part:
    return make_part(name, x1 - x0, y1 - y0, CF.depth, (x0 + x1) / 2, (y0 + y1) / 2, CF.z_pos)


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
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    y0, y1 = CF.y_pos - CF.height / 2, CF.y_pos + CF.height / 2
    sw = bar_width * CF.width
    rh = bar_width * CF.height
    parts = [_bar("stile_left", x0, x0 + sw, y0, y1, CF), _bar("stile_right", x1 - sw, x1, y0, y1, CF),
             _bar("rail_bottom", x0 + sw, x1 - sw, y0, y0 + rh, CF), _bar("rail_top", x0 + sw, x1 - sw, y1 - rh, y1, CF)]
    pitch = (y1 - y0 - 2 * rh) / (num_rails + 1)
    for i in range(1, num_rails + 1):
        yc = y0 + rh + i * pitch
        parts.append(_bar(f"rail_mid_{i}", x0 + sw, x1 - sw, yc - rh / 2, yc + rh / 2, CF))
    if has_center_stile:
        parts.append(_bar("stile_centre", CF.x_pos - sw / 2, CF.x_pos + sw / 2, y0 + rh, y1 - rh, CF))
    return parts
