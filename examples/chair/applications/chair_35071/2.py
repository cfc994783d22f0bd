from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs and a ladder back; rungs spread over the back.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.1, leg_depth=0.1, stretcher_style="none")
    back = ladder_back(group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10, 11, 12, 13, 14]), num_rungs=8, post_width=0.05)
    return legs + back + [make_part("seat_surface", 0.662, 0.132, 0.662, 0.0, -0.14, 0.039)]
