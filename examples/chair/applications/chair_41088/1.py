from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Panel back: posts at the sides, panel in the upper part.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.1, leg_depth=0.09, stretcher_style="none")
    back = panel_back_with_frame(group_parts(parts_in_shape, [5, 6, 7]), post_width=0.12, panel_height=0.6, panel_depth=0.3)
    seat_cushion = make_part("seat_surface", 0.701, 0.166, 0.699, 0.0, -0.234, 0.003)
    return legs + back + [seat_cushion]
