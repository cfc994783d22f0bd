from typing import List


def panel_back_with_frame(CF: CoordFrame, post_width: float = 0.12, panel_height: float = 0.6,
                          panel_depth: float = 0.5, has_top_rail: bool = False) -> List[Part]:
    """
    Description: A framed panel back: two vertical posts at the left and right sides of the frame with one flat back panel filling the space between them at the top, flush with the back face of the posts; an optional top rail caps the posts and the panel across the full width.
    Parts:
        posts: two vertical posts flush with the left and right sides of the frame, as deep as the frame, reaching the top (or the underside of the top rail).
        panel: one flat panel between the inner faces of the posts, hanging from the top of the posts, flush with their back face.
        top_rail: an optional rail across the whole width at the top of the frame, one tenth of the frame height tall.
        Valid options: [3 + (1 if has_top_rail else 0)]
    Parameters:
        post_width (float): width of each post as a fraction of the frame width, range [0.03, 0.3].
        panel_height (float): height of the panel as a fraction of the post height, range [0.2, 1.0].
        panel_depth (float): thickness of the panel along z as a fraction of the frame depth, range [0.2, 1.0].
        has_top_rail (bool): adds the top rail above the posts and the panel.
    """
    pw = CF.width * post_width
    top_rail_h = 0.1 * CF.height
    posts_h = CF.height - top_rail_h if has_top_rail else CF.height
    y_base = CF.y_pos - CF.height / 2
    panel_h = panel_height * posts_h
    panel_d = panel_depth * CF.depth

    left_post = make_part("post_left", pw, posts_h, CF.depth, CF.x_pos - CF.width / 2 + pw / 2, y_base + posts_h / 2, CF.z_pos)
    right_post = make_part("post_right", pw, posts_h, CF.depth, CF.x_pos + CF.width / 2 - pw / 2, y_base + posts_h / 2, CF.z_pos)
    panel = make_part("panel", CF.width - 2 * pw, panel_h, panel_d, CF.x_pos,
                      y_base + posts_h - panel_h / 2, CF.z_pos - (CF.depth - panel_d) / 2)
    parts = [left_post, right_post, panel]
    if has_top_rail:
        parts.append(make_part("top_rail", CF.width, top_rail_h, CF.depth, CF.x_pos, y_base + posts_h + top_rail_h / 2, CF.z_pos))
    return parts
