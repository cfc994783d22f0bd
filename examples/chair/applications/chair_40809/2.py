from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Back: two posts with one wide rung between them.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.11, leg_depth=0.12, stretcher_style="none")
    back = ladder_back(group_parts(parts_in_shape, [5, 6, 7]), num_rungs=1, post_width=0.08, rung_height=0.15, rung_depth=0.6)
    return legs + back + [make_part("seat_surface", 0.792, 0.156, 0.869, 0.0, -0.1, 0.0)]
