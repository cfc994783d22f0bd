from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Slat back: two back posts, a top rail and four vertical slats; the low back rail is a box.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.09, leg_depth=0.11, stretcher_style="none")
    back = slat_back(group_parts(parts_in_shape, [5, 7, 8, 9, 10, 11, 12]), num_slats=4, post_width=0.1, top_rail_height=0.15, slat_fill=0.51)
    low_rail = make_part("back_frame", 0.91, 0.046, 0.06, -0.006, 0.11, -0.289)
    seat_board = make_part("seat_surface", 0.91, 0.121, 0.787, -0.003, 0.015, 0.06)
    return legs + back + [low_rail, seat_board]
