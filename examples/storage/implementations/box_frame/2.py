from typing import List


def box_frame(CF: CoordFrame, panel_thickness: float = 0.05, top_style: str = "inset",
              has_back: bool = True, back_inset: float = 0.0) -> List[Part]:
    """
    Description: The carcass of a cabinet or bookcase: left and right side panels, a top and a bottom panel, and an optional back panel closing the rear of the box; all panels share one thickness.
    Parts:
        sides: two vertical panels flush with the left and right sides of the frame, as deep as the frame.
        top_bottom: two horizontal panels flush with the top and the bottom of the frame, as deep as the frame, either between the sides ("inset") or across the full width with the sides between them ("overlay").
        back: an optional vertical panel filling the opening between sides, top and bottom at the rear of the box, set forward by back_inset.
        Valid options: [4 + (1 if has_back else 0)]
    Parameters:
        panel_thickness (float): panel thickness as a fraction of the smallest of the frame's width, height and depth, range [0.02, 0.4].
        top_style (str): how the top and bottom meet the sides, one of "inset", "overlay".
        has_back (bool): adds the back panel.
        back_inset (float): distance of the back panel from the rear of the frame as a fraction of the frame depth, range [0.0, 0.3].
    """
    t = panel_thickness * min(CF.width, CF.height, CF.depth)
    inner_w = CF.width - 2 * t
    inner_h = CF.height - 2 * t
    parts = []
    if top_style == "inset":
        parts.append(make_part("side", t, CF.height, CF.depth, CF.x_pos - (CF.width - t) / 2, CF.y_pos, CF.z_pos))
        parts.append(make_part("side", t, CF.height, CF.depth, CF.x_pos + (CF.width - t) / 2, CF.y_pos, CF.z_pos))
        parts.append(make_part("top", inner_w, t, CF.depth, CF.x_pos, CF.y_pos + (CF.height - t) / 2, CF.z_pos))
        parts.append(make_part("bottom", inner_w, t, CF.depth, CF.x_pos, CF.y_pos - (CF.height - t) / 2, CF.z_pos))
    else:
        parts.append(make_part("side", t, inner_h, CF.depth, CF.x_pos - (CF.width - t) / 2, CF.y_pos, CF.z_pos))
        parts.append(make_part("side", t, inner_h, CF.depth, CF.x_pos + (CF.width - t) / 2, CF.y_pos, CF.z_pos))
        parts.append(make_part("top", CF.width, t, CF.depth, CF.x_pos, CF.y_pos + (CF.height - t) / 2, CF.z_pos))
        parts.append(make_part("bottom", CF.width, t, CF.depth, CF.x_pos, CF.y_pos - (CF.height - t) / 2, CF.z_pos))
    if has_back:
        # back panel closes the box, offset by the inset
        z_back = CF.z_pos + CF.depth / 2 - back_inset * CF.depth - t / 2
        parts.append(make_part("back", inner_w, inner_h, t, CF.x_pos, CF.y_pos, z_back))
    return parts
