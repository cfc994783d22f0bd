from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Thin-legged chair with a ladder back of eight thin horizontal slats between two posts.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.05, leg_depth=0.05, stretcher_style="none")
    back = ladder_back(group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10, 11, 12, 13, 14]), num_rungs=8, post_width=0.03, rung_height=0.01,
                       rung_depth=0.85, bottom_gap=0.56)
    seat_board = make_part("seat_surface", 0.662, 0.132, 0.662, 0.0, -0.14, 0.039)
    return legs + back + [seat_board]
