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
    W, H, D = CF.width, CF.height, CF.depth
    post_w = post_width * W
    rail_h = top_rail_height * H
    inner_w = W - 2 * post_w
    x_start = CF.x_pos - W / 2 + post_w
    y_floor = CF.y_pos - H / 2

    posts = [make_part(f"post_{s}", post_w, H, D, CF.x_pos + (1 if s == "right" else -1) * (W - post_w) / 2, CF.y_pos, CF.z_pos)
             for s in ["left", "right"]]
    top_rail = make_part("top_rail", inner_w, rail_h, D, CF.x_pos, CF.y_pos + H / 2 - rail_h / 2, CF.z_pos)

    extra = []
    slat_y0 = y_floor
    if has_bottom_rail:
        extra.append(make_part("bottom_rail", inner_w, rail_h / 2, D, CF.x_pos, y_floor + rail_h / 4, CF.z_pos))
        slat_y0 = y_floor + rail_h / 2
    slat_y1 = CF.y_pos + H / 2 - rail_h

    total_slat = slat_fill * inner_w
    each = total_slat / num_slats
    space = (inner_w - total_slat) / (num_slats + 1)
    slats = [make_part(f"slat_{i}", each, slat_y1 - slat_y0, D * 0.6,
                       x_start + space * (i + 1) + each * (i + 0.5), (slat_y0 + slat_y1) / 2, CF.z_pos)
             for i in range(num_slats)]
    return posts + [top_rail] + slats + extra
