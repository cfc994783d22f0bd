from typing import List


def slat_back(CF: CoordFrame, num_slats: int = 4, post_width: float = 0.1,
              top_rail_height: float = 0.15, slat_fill: float = 0.5,
              has_bottom_rail: bool = False) -> List[Part]:
    """
    Description: A spindle or slat back: two full-height posts at the left and right sides of the frame, a top rail between them flush with the top of the frame, and vertical slats evenly spaced in the opening below the rail; an optional bottom rail closes the opening at the bottom.
    Parts:
        posts: two vertical posts flush with the left and right sides of the frame, as deep as the frame.
        top_rail: one horizontal rail between the posts at the top of the frame.
        slats: num_slats vertical slats between the posts, from the bottom (or the bottom rail) up to the top rail, with equal gaps between slats and posts.
        bottom_rail: an optional rail between the posts at the bottom of the frame, half as tall as the top rail.
        Valid options: [num_slats + 3 + (1 if has_bottom_rail else 0)]
    Parameters:
        num_slats (int): number of vertical slats, range [1, 9].
        post_width (float): width of each post as a fraction of the frame width, range [0.03, 0.2].
        top_rail_height (float): height of the top rail as a fraction of the frame height, range [0.05, 0.3].
        slat_fill (float): fraction of the opening between the posts covered by the slats together, range [0.1, 0.9].
        has_bottom_rail (bool): adds a rail between the posts at the bottom of the frame.
    """
    post_w = CF.width * post_width
    rail_h = CF.height * top_rail_height
    opening = CF.width - 2 * post_w
    slat_w = opening * slat_fill / num_slats
    gap = (opening - slat_w * num_slats) / (num_slats + 1)
    y_lo = CF.y_pos - CF.height / 2 + (rail_h / 2 if has_bottom_rail else 0.0)
    y_hi = CF.y_pos + CF.height / 2 - rail_h

    parts = [make_part("post_l", post_w, CF.height, CF.depth, CF.x_pos - CF.width / 2 + post_w / 2, CF.y_pos, CF.z_pos),
             make_part("post_r", post_w, CF.height, CF.depth, CF.x_pos + CF.width / 2 - post_w / 2, CF.y_pos, CF.z_pos),
             make_part("top_rail", opening, rail_h, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - rail_h / 2, CF.z_pos)]
    # place slats symmetrically in pairs around the centre line
    pitch = slat_w + gap
    for i in range(num_slats / 2):
        offset = (i + 0.5) * pitch
        for s in [-1, 1]:
            parts.append(make_part("slat", slat_w, y_hi - y_lo, CF.depth * 0.6, CF.x_pos + s * offset, (y_lo + y_hi) / 2, CF.z_pos))
    if num_slats % 2 == 1:
        parts.append(make_part("slat_centre", slat_w, y_hi - y_lo, CF.depth * 0.6, CF.x_pos, (y_lo + y_hi) / 2, CF.z_pos))
    if has_bottom_rail:
        parts.append(make_part("bottom_rail", opening, rail_h / 2, CF.depth, CF.x_pos, CF.y_pos - CF.height / 2 + rail_h / 4, CF.z_pos))
    return parts
