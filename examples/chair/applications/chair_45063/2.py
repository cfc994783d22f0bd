from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs, two-post arms, seat and back cushions.
    leg_cf = group_parts(parts_in_shape, [2, 3, 4, 5])
    legs = four_leg_base(leg_cf, leg_width=0.15, leg_depth=0.16, stretcher_style="none")
    arm_cf = group_parts(parts_in_shape, [6, 7, 8, 9, 10, 11])
    arms = armrests(arm_cf, arm_width=0.1, style="two_post", rest_height=0.5, support_depth=0.2)
    seat_cushion = make_part("seat_surface", 0.818, 0.196, 0.961, 0.002, -0.054, 0.0)
    back_cushion = make_part("back_surface", 0.817, 0.733, 0.255, -0.002, 0.41, -0.351)
    return legs + arms + [seat_cushion, back_cushion]
