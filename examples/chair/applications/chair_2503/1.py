from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Spindle back: outer spindles act as posts, crest rail on top, three slats between.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.08, leg_depth=0.1, stretcher_style="none")
    back_cf = group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10])
    back = slat_back(back_cf, num_slats=3, post_width=0.07, top_rail_height=0.21, slat_fill=0.26)
    return legs + back + [make_part("seat_surface", 0.887, 0.099, 0.852, 0.002, -0.199, 0.0)]
