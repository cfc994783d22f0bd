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
    lw = leg_width * CF.width
    ld = leg_depth * CF.depth
    x_left = CF.x_pos - CF.width / 2 + lw / 2
    x_right = CF.x_pos + CF.width / 2 - lw / 2
    z_back = CF.z_pos - CF.depth / 2 + ld / 2
    z_front = CF.z_pos + CF.depth / 2 - ld / 2

    parts = []
    for x in [x_left, x_right]:
        for z in [z_back, z_front]:
            side = "left" if x < CF.x_pos else "right"
            end = "front" if z > CF.z_pos else "back"
            parts.append(make_part(f"leg_{end}_{side}", lw, CF.height, ld, x, CF.y_pos, z))

    if stretcher_style == "none":
        return parts

    bar_t = stretcher_thickness * CF.height
    bar_y = CF.y_pos - CF.height / 2 + stretcher_height * CF.height
    side_len = (z_front - z_back) - ld
    for x, side in [(x_left, "left"), (x_right, "right")]:
        parts.append(make_part(f"stretcher_{side}", 0.6 * lw, bar_t, side_len, x, bar_y, CF.z_pos))

    if stretcher_style == "h":
        cross_len = (x_right - x_left) - 0.6 * lw
        parts.append(make_part("stretcher_middle", cross_len, bar_t, 0.6 * ld, CF.x_pos, bar_y, CF.z_pos))
    elif stretcher_style == "box":
        span = (x_right - x_left) - lw
        for z, end in [(z_back, "back"), (z_front, "front")]:
            parts.append(make_part(f"stretcher_{end}", span, bar_t, 0.6 * ld, CF.x_pos, bar_y, z))
    return parts
