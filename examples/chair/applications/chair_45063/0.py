from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs; each arm is a rest carried by two small supports.
    legs = four_leg_base(group_parts(parts_in_shape, [2, 3, 4, 5]), leg_width=0.15, leg_depth=0.16, stretcher_style="none")
    arms = armrests(group_parts(parts_in_shape, [6, 7, 8, 9, 10, 11]), arm_width=0.05, style="two_post", rest_height=0.26, support_depth=0.25)
    return legs + arms + [make_part("seat_surface", 0.818, 0.196, 0.961, 0.002, -0.054, 0.0), make_part("back_surface", 0.817, 0.733, 0.255, -0.002, 0.41, -0.351)]
