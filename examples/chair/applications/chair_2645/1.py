from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs explained by the base function, the rest as boxes.
    legs_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    legs = four_leg_base(legs_cf, leg_width=0.2, leg_depth=0.15, stretcher_style="none")
    return legs + [make_part("back_surface", 0.822, 0.935, 0.179, -0.003, 0.34, -0.33), make_part("seat_surface", 0.748, 0.048, 0.632, 0.003, 0.077, 0.074), make_part("seat_support", 0.822, 0.178, 0.667, 0.003, -0.036, 0.087)]
