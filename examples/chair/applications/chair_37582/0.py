from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs; back = two thin side posts holding a panel near their top.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.08, leg_depth=0.07, stretcher_style="none")
    back = panel_back_with_frame(group_parts(parts_in_shape, [5, 6, 7]), post_width=0.03, panel_height=0.5, panel_depth=0.36)
    seat_cushion = make_part("seat_surface", 0.832, 0.184, 0.887, 0.0, 0.09, 0.028)
    return legs + back + [seat_cushion]
