from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Simple chair: four legs, seat board, tall back board.
    legs = four_leg_base(group_parts(parts_in_shape, [2, 3, 4, 5]), leg_width=0.17, leg_depth=0.2, stretcher_style="none")
    return legs + [make_part("seat_surface", 0.676, 0.166, 0.543, -0.004, -0.215, 0.075), make_part("back_surface", 0.676, 1.178, 0.156, 0.002, 0.285, -0.263)]
