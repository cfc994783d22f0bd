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
    bar = 0.05 * min(CF.width, CF.height)
    left = CF.x_pos - CF.width / 2
    right = CF.x_pos + CF.width / 2
    y_lo = CF.y_pos - CF.height / 2
    y_hi = CF.y_pos + CF.height / 2
    bars = [make_part("frame_bar", bar, CF.height, CF.depth, left + bar / 2, CF.y_pos, CF.z_pos),
            make_part("frame_bar", bar, CF.height, CF.depth, right - bar / 2, CF.y_pos, CF.z_pos)]
    rail_ys = [y_lo + bar / 2, y_hi - bar / 2]
    step = (CF.height - 2 * bar) / (num_rails + 1)
    rail_ys += [y_lo + bar + k * step for k in range(1, num_rails + 1)]
    bars += [make_part("frame_bar", CF.width - 2 * bar, bar, CF.depth, CF.x_pos, y, CF.z_pos) for y in rail_ys]
    if has_center_stile:
        bars.append(make_part("frame_bar", bar, CF.height - 2 * bar, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos))
    return bars
