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
    pw = post_width * CF.width
    rail_h = top_rail_height * CF.height
    bottom_h = 0.5 * rail_h if has_bottom_rail else 0.0
    left = CF.x_pos - CF.width / 2
    right = CF.x_pos + CF.width / 2
    bottom = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2

    opening = CF.width - 2 * pw
    slat_w = slat_fill * opening / num_slats
    gap = (opening - num_slats * slat_w) / (num_slats + 1)

    parts = [
        make_part("post_left", pw, CF.height, CF.depth, left + pw / 2, CF.y_pos, CF.z_pos),
        make_part("post_right", pw, CF.height, CF.depth, right - pw / 2, CF.y_pos, CF.z_pos),
        make_part("top_rail", opening, rail_h, CF.depth, CF.x_pos, top - rail_h / 2, CF.z_pos),
    ]
    slat_bottom = bottom + bottom_h
    slat_top = top - rail_h
    for i in range(num_slats):
        x = left + pw + gap + slat_w / 2 + i * (slat_w + gap)
        parts.append(make_part(f"slat_{i}", slat_w, slat_top - slat_bottom, 0.6 * CF.depth, x,
                               (slat_top + slat_bottom) / 2, CF.z_pos))
    if has_bottom_rail:
        parts.append(make_part("bottom_rail", opening, bottom_h, CF.depth, CF.x_pos, bottom + bottom_h / 2, CF.z_pos))
    return parts
