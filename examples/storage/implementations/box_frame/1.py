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
    thickness = min(CF.width, CF.height, CF.depth) * panel_thickness
    half_w, half_h, half_d = CF.width / 2, CF.height / 2, CF.depth / 2
    overlay = top_style == "overlay"
    panels = []
    # side panels
    for side, s in (("left", -1), ("right", 1)):
        h = CF.height - 2 * thickness if overlay else CF.height
        panels.append(make_part(f"frame_panel_{side}", thickness, h, CF.depth,
                                CF.x_pos + s * (half_w - thickness / 2), CF.y_pos, CF.z_pos))
    # top and bottom panels
    for name, s in (("bottom", -1), ("top", 1)):
        w = CF.width if overlay else CF.width - 2 * thickness
        panels.append(make_part(f"frame_panel_{name}", w, thickness, CF.depth,
                                CF.x_pos, CF.y_pos + s * (half_h - thickness / 2), CF.z_pos))
    if has_back:
        panels.append(make_part("frame_panel_back", CF.width - 2 * thickness, CF.height - 2 * thickness, thickness,
                                CF.x_pos, CF.y_pos, CF.z_pos - half_d + back_inset * CF.depth + thickness / 2))
    return panels
