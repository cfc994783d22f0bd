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
    # Standard dining chair proportions: seat at 45 cm, 50 cm square footprint.
    seat_height = 0.45
    footprint = 0.5
    lw = leg_width * footprint
    ld = leg_depth * footprint
    y = -0.5 + seat_height / 2
    parts = []
    for i, (sx, sz) in enumerate([(-1, -1), (1, -1), (-1, 1), (1, 1)]):
        x = sx * (footprint / 2 - lw / 2)
        z = sz * (footprint / 2 - ld / 2)
        parts.append(make_part(f"leg_{i}", lw, seat_height, ld, x, y, z))
    if stretcher_style == "none":
        return parts
    bar_y = -0.5 + stretcher_height * seat_height
    bar_t = stretcher_thickness * seat_height
    for sx in [-1, 1]:
        parts.append(make_part("side_stretcher", lw * 0.6, bar_t, footprint - 2 * ld,
                               sx * (footprint / 2 - lw / 2), bar_y, 0.0))
    if stretcher_style == "h":
        parts.append(make_part("cross_stretcher", footprint - 2 * lw, bar_t, ld * 0.6, 0.0, bar_y, 0.0))
    elif stretcher_style == "box":
        for sz in [-1, 1]:
            parts.append(make_part("end_stretcher", footprint - 2 * lw, bar_t, ld * 0.6,
                                   0.0, bar_y, sz * (footprint / 2 - ld / 2)))
    return parts
