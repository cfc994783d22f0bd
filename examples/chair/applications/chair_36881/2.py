from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Five-spindle back, legs and seat.
    base_cf = group_parts(parts_in_shape, [0, 1, 2, 3])
    base = four_leg_base(base_cf, leg_width=0.09, leg_depth=0.1, stretcher_style="none")
    seat_cf = group_parts(parts_in_shape, [4, 5])
    seat_parts = seat(seat_cf, surface_thickness=0.3, support_style="slab")
    back = slat_back(group_parts(parts_in_shape, [6, 7, 8, 9, 10, 11]), num_slats=5, post_width=0.05, top_rail_height=0.2, slat_fill=0.4)
    return base + seat_parts + back
