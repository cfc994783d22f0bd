from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Framed back with a top rail over posts and panel.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.08, leg_depth=0.07, stretcher_style="none")
    back = panel_back_with_frame(group_parts(parts_in_shape, [5, 6, 7]), post_width=0.04, panel_height=0.5, panel_depth=0.3, has_top_rail=True)
    return legs + back + [make_part("seat_surface", 0.832, 0.184, 0.887, 0.0, 0.09, 0.028)]
