from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four-legged chair with a boxy seat. Legs only, no stretchers.
    leg_cf = group_parts(parts_in_shape, [2, 3, 4, 5])
    legs = four_leg_base(leg_cf, leg_width=0.13, leg_depth=0.3, stretcher_style="none")
    parts = [make_part("back_surface", 0.677, 0.87, 0.111, -0.002, 0.345, -0.47), make_part("seat_support", 0.677, 0.184, 0.683, 0.002, -0.167, -0.178)]
    return parts + legs
