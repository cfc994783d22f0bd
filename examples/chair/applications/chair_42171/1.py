from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Framed panel back between two posts.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.08, leg_depth=0.1, stretcher_style="none")
    back = panel_back_with_frame(group_parts(parts_in_shape, [5, 6, 7]), post_width=0.07, panel_height=0.47, panel_depth=1.0)
    return legs + back + [make_part("seat_surface", 0.974, 0.207, 0.825, 0.003, 0.089, 0.022)]
