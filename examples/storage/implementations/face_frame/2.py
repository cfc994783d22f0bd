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
    stile_w = CF.width * bar_width
    rail_h = CF.height * bar_width
    x_l = CF.x_pos - (CF.width - stile_w) / 2
    x_r = CF.x_pos + (CF.width - stile_w) / 2
    stiles = [make_part(name, stile_w, CF.height, CF.depth, x, CF.y_pos, CF.z_pos) for name, x in [("stile_left", x_l), ("stile_right", x_r)]]
    n_gaps = num_rails + 1
    open_h = CF.height - 2 * rail_h
    ys = [CF.y_pos - (CF.height - rail_h) / 2, CF.y_pos + (CF.height - rail_h) / 2]
    ys += [CF.y_pos - open_h / 2 + open_h * (k + 1) / n_gaps for k in range(num_rails)]
    rails = [make_part(f"rail_{k}", CF.width - 2 * stile_w, rail_h, CF.depth, CF.x_pos, y, CF.z_pos) for k, y in enumerate(ys)]
    centre = [make_part("centre_stile", stile_w, open_h, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)] if has_center_stile else []
    return stiles + rails + centre
