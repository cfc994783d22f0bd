# corpus: four-leg chair base with a module-level dict enum table, nested for loops over signs, optional stretchers
# expect: ok
from typing import List

LEG_DEPTH_RATIOS = {"square": 1.0, "rectangular": 1.5, "slim": 0.7}
STRETCHER_HEIGHT = 0.25


def four_leg_base(CF: CoordFrame, leg_width: float = 0.08, leg_style: str = "square",
                  has_stretchers: bool = False) -> List[Part]:
    """
    Description: Four vertical legs standing at the corners of the frame, each as tall as the
        frame, with optional side stretchers joining the front and back legs near the floor.
    Parts:
        legs: one leg at each corner of the frame.
        stretchers: one bar on each side between the front and back legs.
        Valid options: [4, 6]
    Parameters:
        leg_width (float): leg side as a fraction of the frame width, range [0.03, 0.3].
        leg_style (str): cross-section of the legs, one of "square", "rectangular", "slim".
        has_stretchers (bool): adds a low stretcher on the left and right sides.
    """
    assert all(r > 0 for r in LEG_DEPTH_RATIOS.values())
    parts = []
    leg_w = CF.width * leg_width
    leg_d = min(leg_w * LEG_DEPTH_RATIOS[leg_style], CF.depth * 0.45)
    half_w = CF.width / 2 - leg_w / 2
    half_d = CF.depth / 2 - leg_d / 2
    for x_sign in [-1, 1]:
        for z_sign in [-1, 1]:
            x = CF.x_pos + x_sign * half_w
            z = CF.z_pos + z_sign * half_d
            parts.append(make_part("leg", leg_w, CF.height, leg_d, x, CF.y_pos, z))
    if has_stretchers:
        bar_h = leg_w * 0.5
        bar_y = CF.y_pos - CF.height / 2 + CF.height * STRETCHER_HEIGHT
        span = CF.depth - 2 * leg_d
        for x_sign in [-1, 1]:
            x = CF.x_pos + x_sign * half_w
            parts.append(make_part("stretcher", leg_w * 0.6, bar_h, span, x, bar_y, CF.z_pos))
    return parts
