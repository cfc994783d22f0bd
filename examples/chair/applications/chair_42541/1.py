from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Back panel held by two side posts.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.16, leg_depth=0.16, stretcher_style="none")
    back = panel_back_with_frame(group_parts(parts_in_shape, [5, 6, 7]), post_width=0.07, panel_height=0.64, panel_depth=0.85)
    return legs + back + [make_part("seat_surface", 0.877, 0.101, 0.858, -0.001, -0.09, 0.002)]
