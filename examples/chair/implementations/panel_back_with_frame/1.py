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
    post_w = CF.width * post_width
    rail = CF.height * 0.1 if has_top_rail else 0.0
    post_h = CF.height - rail
    post_y = CF.y_pos - CF.height / 2 + post_h / 2
    panel_h = post_h * panel_height
    panel_d = CF.depth * panel_depth
    # panel sits against the back of the posts (chair backs face -z)
    panel_z = CF.z_pos + CF.depth / 2 + panel_d / 2
    panel_y = CF.y_pos - CF.height / 2 + post_h - panel_h / 2

    result = [
        make_part("back_post_left", post_w, post_h, CF.depth, CF.x_pos - CF.width / 2 + post_w / 2, post_y, CF.z_pos),
        make_part("back_post_right", post_w, post_h, CF.depth, CF.x_pos + CF.width / 2 - post_w / 2, post_y, CF.z_pos),
        make_part("back_panel", CF.width - 2 * post_w, panel_h, panel_d, CF.x_pos, panel_y, panel_z),
    ]
    if has_top_rail:
        result.append(make_part("top_rail", CF.width, rail, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - rail / 2, CF.z_pos))
    return result
