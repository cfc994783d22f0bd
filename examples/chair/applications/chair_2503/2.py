from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Slat back with five slats under a top rail.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.16, leg_depth=0.1, stretcher_style="none")
    back = slat_back(group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10]), num_slats=5, post_width=0.08, top_rail_height=0.2, slat_fill=0.4)
    seat_board = make_part("seat_surface", 0.887, 0.099, 0.852, 0.002, -0.199, 0.0)
    return legs + back + [seat_board]
