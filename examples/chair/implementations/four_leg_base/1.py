from typing import List


def four_leg_base(CF: CoordFrame, leg_width: float = 0.08, leg_depth: float = 0.08,
                  stretcher_style: str = "h", stretcher_height: float = 0.3,
                  stretcher_thickness: float = 0.05) -> List[Part]:
    """
    Description: Four vertical legs standing in the corners of the frame, each as tall as the frame, optionally tied together by low bar stretchers.
    Parts:
        legs: four vertical legs, one in each corner of the frame, flush with its sides.
        stretchers: thin horizontal bars between the legs: none; one along z on each side ("side"); the two side bars plus a cross bar along x between them ("h"); or one between every pair of neighbouring legs ("box").
        Valid options: [4, 6, 7, 8]
    Parameters:
        leg_width (float): leg size along x as a fraction of the frame width, range [0.04, 0.3].
        leg_depth (float): leg size along z as a fraction of the frame depth, range [0.04, 0.3].
        stretcher_style (str): which stretchers join the legs, one of "none", "side", "h", "box".
        stretcher_height (float): height of the stretcher centres above the bottom of the frame, as a fraction of the frame height, range [0.1, 0.6].
        stretcher_thickness (float): vertical thickness of each stretcher as a fraction of the frame height, range [0.02, 0.1].
    """
    # Leg dimensions in absolute units
    leg_w = CF.width * leg_width
    leg_d = CF.depth * leg_depth
    half_w = CF.width / 2
    half_d = CF.depth / 2

    # (x sign, z sign, label) for each corner
    corners = [(-1, -1, "back_left"), (1, -1, "back_right"), (-1, 1, "front_left"), (1, 1, "front_right")]
    legs = [
        make_part(f"leg_{label}", leg_w, CF.height, leg_d,
                  CF.x_pos + sx * (half_w - leg_w / 2), CF.y_pos, CF.z_pos + sz * (half_d - leg_d / 2))
        for sx, sz, label in corners
    ]

    bar_h = CF.height * stretcher_thickness
    bar_y = CF.y_pos - CF.height / 2 + CF.height * stretcher_height
    bar_w = leg_w * 0.6
    bar_d = leg_d * 0.6
    inner_w = CF.width - 2 * leg_w   # gap between left and right legs
    inner_d = CF.depth - 2 * leg_d   # gap between back and front legs

    stretchers = []
    if stretcher_style in ("side", "h", "box"):
        for sx, label in [(-1, "left"), (1, "right")]:
            x = CF.x_pos + sx * (half_w - leg_w / 2)
            stretchers.append(make_part(f"side_stretcher_{label}", bar_w, bar_h, inner_d, x, bar_y, CF.z_pos))
    if stretcher_style == "h":
        stretchers.append(make_part("h_stretcher", CF.width - 2 * leg_w + (leg_w - bar_w), bar_h, bar_d,
                                    CF.x_pos, bar_y, CF.z_pos))
    if stretcher_style == "box":
        for sz, label in [(-1, "back"), (1, "front")]:
            z = CF.z_pos + sz * (half_d - leg_d / 2)
            stretchers.append(make_part(f"{label}_stretcher", inner_w, bar_h, bar_d, CF.x_pos, bar_y, z))
    return legs + stretchers
