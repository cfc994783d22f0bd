# corpus: chair armrests: per-side tuple loop, style dict of support positions inside the function, isinstance/float coercion, pad overhang via min()
# expect: ok
from typing import List, Dict


def armrests(CF: CoordFrame, pad_width: float = 0.1, pad_thickness: float = 0.08,
             support_style: str = "post", support_setback: float = 0.15) -> List[Part]:
    """
    Description: A pair of armrests on the left and right edges of the frame: a flat pad on top
        running the full depth, held up by front and/or back supports or by a solid side panel.
    Parts:
        pads: one arm pad per side at the top of the frame.
        supports: the posts or panel under each pad.
        Valid options: [4, 6]
    Parameters:
        pad_width (float): pad width as a fraction of the frame width, range [0.04, 0.3].
        pad_thickness (float): pad thickness as a fraction of the frame height, range [0.03, 0.2].
        support_style (str): what holds each pad up, one of "post", "loop", "panel".
        support_setback (float): how far the posts sit back from the front end of the pad, as a fraction of the frame depth, range [0.0, 0.3].
    """
    if isinstance(pad_width, int):
        pad_width = float(pad_width)
    pw = CF.width * pad_width
    pt = CF.height * pad_thickness
    support_h = CF.height - pt
    post = min(pw * 0.8, CF.depth * 0.2)
    setback = CF.depth * support_setback
    front = CF.z_pos + CF.depth / 2
    back = CF.z_pos - CF.depth / 2
    # z centres of the supports for every style; the panel is handled separately
    layouts: Dict[str, List[float]] = {
        "post": [front - setback - post / 2],
        "loop": [front - setback - post / 2, back + post / 2],
        "panel": [],
    }
    y_support = CF.y_pos - CF.height / 2 + support_h / 2
    parts = []
    for side, sign in (("left", -1), ("right", 1)):
        x = CF.x_pos + sign * (CF.width / 2 - pw / 2)
        parts.append(make_part(f"{side}_arm_pad", pw, pt, CF.depth, x, CF.y_pos + CF.height / 2 - pt / 2, CF.z_pos))
        if support_style == "panel":
            panel_d = CF.depth - setback
            parts.append(make_part(f"{side}_arm_panel", pw * 0.6, support_h, panel_d, x, y_support,
                                   back + panel_d / 2))
            continue
        for j, z in enumerate(layouts[support_style]):
            parts.append(make_part(f"{side}_arm_post_{j}", post, support_h, post, x, y_support, z))
    return parts
