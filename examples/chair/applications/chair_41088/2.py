from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # The seat sits on the legs: one base for both.
    base = four_leg_base(group_parts(parts_in_shape, [0, 1, 2, 3, 4]), leg_width=0.1, leg_depth=0.09, stretcher_style="none")
    back = panel_back_with_frame(group_parts(parts_in_shape, [5, 6, 7]), post_width=0.12, panel_height=1.0, panel_depth=0.9)
    return base + back
