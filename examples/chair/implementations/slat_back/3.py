from typing import List


def _between(name: str, x0: float, x1: float, y0: float, y1: float, z0: float, z1: float) -> Part:
    return make_part(name, x1 - x0, y1 - y0, z1 - z0, 0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1))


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
    x0, x1 = CF.x_pos - 0.5 * CF.width, CF.x_pos + 0.5 * CF.width
    y0, y1 = CF.y_pos - 0.5 * CF.height, CF.y_pos + 0.5 * CF.height
    z0, z1 = CF.z_pos - 0.5 * CF.depth, CF.z_pos + 0.5 * CF.depth
    pw = post_width * CF.width
    rail = top_rail_height * CF.height
    bottom_rail = 0.5 * rail if has_bottom_rail else 0.0

    parts = [_between("post_left", x0, x0 + pw, y0, y1, z0, z1),
             _between("post_right", x1 - pw, x1, y0, y1, z0, z1),
             _between("top_rail", x0 + pw, x1 - pw, y1 - rail, y1, z0, z1)]
    if has_bottom_rail:
        parts.append(_between("bottom_rail", x0 + pw, x1 - pw, y0, y0 + bottom_rail, z0, z1))

    inner = (x1 - pw) - (x0 + pw)
    sw = slat_fill * inner / num_slats
    gap = (1.0 - slat_fill) * inner / (num_slats + 1)
    sz0 = CF.z_pos - 0.3 * CF.depth
    sz1 = CF.z_pos + 0.3 * CF.depth
    cursor = x0 + pw + gap
    for i in range(num_slats):
        parts.append(_between(f"slat_{i}", cursor, cursor + sw, y0 + bottom_rail, y1 - rail, sz0, sz1))
        cursor += sw + gap
    return parts
