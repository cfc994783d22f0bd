from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # H-stretcher base and a two-rung ladder back.
    base = four_leg_base(group_parts(parts_in_shape, [1, 2, 8, 9, 10, 11, 12, 13]), leg_width=0.08, leg_depth=0.11, stretcher_style="h",
                         stretcher_height=0.25, stretcher_thickness=0.06)
    back = ladder_back(group_parts(parts_in_shape, [3, 4, 5, 6, 7]), num_rungs=2, post_width=0.07, rung_height=0.11, rung_depth=0.3,
                       bottom_gap=0.2)
    return base + back + [make_part("seat_surface", 0.662, 0.117, 0.66, 0.001, -0.162, 0.026)]
