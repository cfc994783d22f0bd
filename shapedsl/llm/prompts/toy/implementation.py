def headboard(CF: CoordFrame, style: str = "slats", num_slats: int = 4) -> List[Part]:
    """
    Description: A headboard filling the frame: a solid panel, or two posts with vertical slats between them.
    Parts:
        panel: a solid panel under a cap rail, filling the frame ("panel"), or two full-height posts at the sides joined by a top rail ("slats").
        slats: num_slats vertical slats evenly spaced between the posts, hanging from the top rail to the bottom of the frame ("slats" only).
        Valid options: [2 if style == "panel" else 3 + num_slats]
    Parameters:
        style (str): construction, one of "panel", "slats".
        num_slats (int): number of slats between the posts, range [2, 8].
    """
    if style == "panel":
        top_h = CF.height * 0.3
        panel = make_part("panel", CF.width, CF.height - top_h, CF.depth, CF.x_pos, CF.y_pos - top_h / 2, CF.z_pos)
        cap = make_part("cap", CF.width, top_h, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - top_h / 2, CF.z_pos)
        return [panel, cap]
    post_w = CF.width * 0.08
    parts = []
    for side in (-1, 1):
        x = CF.x_pos + side * (CF.width / 2 - post_w / 2)
        parts.append(make_part("post", post_w, CF.height, CF.depth, x, CF.y_pos, CF.z_pos))
    inner = CF.width - 2 * post_w
    rail_h = CF.height * 0.15
    parts.append(make_part("top_rail", inner, rail_h, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - rail_h / 2, CF.z_pos))
    slat_w = inner / (2 * num_slats + 1)
    slat_h = CF.height - rail_h
    for i in range(num_slats):
        x = CF.x_pos - inner / 2 + slat_w * (2 * i + 1.5)
        parts.append(make_part(f"slat_{i}", slat_w, slat_h, CF.depth * 0.5, x, CF.y_pos - rail_h / 2, CF.z_pos))
    return parts
