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
    pw = post_width * CF.width
    pd = panel_depth * CF.depth
    rail_h = 0.1 * CF.height if has_top_rail else 0.0
    bottom = CF.y_pos - CF.height / 2
    post_top = CF.y_pos + CF.height / 2 - rail_h
    post_h = post_top - bottom
    ph = panel_height * post_h

    parts = []
    for side, sign in [("left", -1), ("right", 1)]:
        parts.append(make_part(f"post_{side}", pw, post_h, CF.depth, CF.x_pos + sign * (CF.width - pw) / 2,
                               bottom + post_h / 2, CF.z_pos))
    parts.append(make_part("panel", CF.width - 2 * pw, ph, pd, CF.x_pos, post_top - ph / 2,
                           CF.z_pos - CF.depth / 2 + pd / 2))
    if has_top_rail:
        parts.append(make_part("top_rail", CF.width, rail_h, CF.depth, CF.x_pos, post_top + rail_h / 2, CF.z_pos))
    return parts
