from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs; the back is a wide top panel carried by two short posts, kept as boxes.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.08, leg_depth=0.1, stretcher_style="none")
    return legs + [make_part("seat_surface", 0.974, 0.207, 0.825, 0.003, 0.089, 0.022), make_part("back_surface", 1.058, 0.252, 0.163, 0.0, 0.603, -0.353), make_part("back_frame", 0.071, 0.284, 0.087, -0.449, 0.335, -0.344), make_part("back_frame", 0.071, 0.284, 0.087, 0.449, 0.335, -0.344)]
