from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs, a back panel held between two back-frame posts.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.11, leg_depth=0.12, stretcher_style="none")
    back = panel_back_with_frame(group_parts(parts_in_shape, [5, 6, 7]), post_width=0.07, panel_height=0.98, panel_depth=0.67)
    seat_board = make_part("seat_surface", 0.792, 0.156, 0.869, 0.0, -0.1, 0.0)
    return legs + back + [seat_board]
