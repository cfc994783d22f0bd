from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four square legs under a seat and a back.
    legs_cf = group_parts(parts_in_shape, [2, 3, 4, 5])
    legs = four_leg_base(legs_cf, leg_width=0.15, leg_depth=0.15, stretcher_style="none")
    seat_board = make_part("seat_surface", 0.676, 0.166, 0.543, -0.004, -0.215, 0.075)
    back_board = make_part("back_surface", 0.676, 1.178, 0.156, 0.002, 0.285, -0.263)
    return legs + [seat_board, back_board]
