from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Ladder back with seven rungs.
    back_cf = group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10, 11, 12, 13, 14])
    back = ladder_back(back_cf, num_rungs=7, post_width=0.05, rung_height=0.02, rung_depth=0.8, bottom_gap=0.5)
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.05, leg_depth=0.08, stretcher_style="none")
    return legs + back + [make_part("seat_surface", 0.662, 0.132, 0.662, 0.0, -0.14, 0.039)]
