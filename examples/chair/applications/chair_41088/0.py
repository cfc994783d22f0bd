from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs; tall back panel between two back-frame posts.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.1, leg_depth=0.09, stretcher_style="none")
    back = panel_back_with_frame(group_parts(parts_in_shape, [5, 6, 7]), post_width=0.12, panel_height=1.0, panel_depth=0.96)
    return legs + back + [make_part("seat_surface", 0.701, 0.166, 0.699, 0.0, -0.234, 0.003)]
