from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Back: posts with a top rail across the full width.
    legs_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    legs = four_leg_base(legs_cf, leg_width=0.16, leg_depth=0.1, stretcher_style="none")
    back_cf = group_parts(parts_in_shape, [5, 6, 7])
    back = panel_back_with_frame(back_cf, post_width=0.07, panel_height=0.5, panel_depth=0.5, has_top_rail=True)
    return legs + back + [make_part("seat_surface", 0.974, 0.207, 0.825, 0.003, 0.089, 0.022)]
