from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Panel back between two posts, four legs.
    base_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    base = four_leg_base(base_cf, leg_width=0.16, leg_depth=0.07, stretcher_style="none")
    back_cf = group_parts(parts_in_shape, [5, 6, 7])
    back = panel_back_with_frame(back_cf, post_width=0.12, panel_height=0.9)
    return base + back + [make_part("seat_surface", 0.832, 0.184, 0.887, 0.0, 0.09, 0.028)]
