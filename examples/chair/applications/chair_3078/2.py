from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four tall legs; the three stretcher bars are written out as boxes.
    legs_cf = group_parts(parts_in_shape, [3, 5, 6, 8])
    legs = four_leg_base(legs_cf, leg_width=0.13, leg_depth=0.11, stretcher_style="none")
    bars = [make_part("bar_stretcher", 0.47, 0.038, 0.038, 0.0, -0.396, 0.343), make_part("bar_stretcher", 0.054, 0.047, 0.598, -0.28, -0.306, 0.009), make_part("bar_stretcher", 0.054, 0.047, 0.598, 0.28, -0.306, 0.009)]
    return legs + bars + [make_part("seat_surface", 0.628, 0.177, 0.553, 0.0, 0.227, 0.093), make_part("back_surface", 0.628, 0.733, 0.189, 0.0, 0.508, -0.275)]
