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
    x_min = CF.x_pos - CF.width / 2
    x_max = CF.x_pos + CF.width / 2
    y_min = CF.y_pos - CF.height / 2
    y_max = CF.y_pos + CF.height / 2
    z_min = CF.z_pos - CF.depth / 2
    z_max = CF.z_pos + CF.depth / 2
    post_w = post_width * CF.width
    y_post_top = y_max - 0.1 * CF.height if has_top_rail else y_max
    y_panel_bottom = y_post_top - panel_height * (y_post_top - y_min)
    z_panel_front = z_min + panel_depth * CF.depth

    boxes = [
        ("post_left", x_min, x_min + post_w, y_min, y_post_top, z_min, z_max),
        ("post_right", x_max - post_w, x_max, y_min, y_post_top, z_min, z_max),
        ("panel", x_min + post_w, x_max - post_w, y_panel_bottom, y_post_top, z_min, z_panel_front),
    ]
    if has_top_rail:
        boxes.append(("top_rail", x_min, x_max, y_post_top, y_max, z_min, z_max))
    return [make_part(n, b - a, d - c, f - e, (a + b) / 2, (c + d) / 2, (e + f) / 2) for n, a, b, c, d, e, f in boxes]
