from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Spindle back: crest rail on top, outer spindles as posts, three slats in between.
    legs = four_leg_base(group_parts(parts_in_shape, [0, 1, 2, 3]), leg_width=0.18, leg_depth=0.2, stretcher_style="none")
    seat_parts = seat(group_parts(parts_in_shape, [4, 5]), surface_thickness=0.55, support_style="slab")
    back = slat_back(group_parts(parts_in_shape, [6, 7, 8, 9, 10, 11]), num_slats=3, post_width=0.07, top_rail_height=0.22, slat_fill=0.23)
    return legs + seat_parts + back
