from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Slat back with top and bottom rails, six slats.
    parts = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.09, leg_depth=0.11, stretcher_style="none")
    parts += slat_back(group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10, 11, 12]), num_slats=6, post_width=0.1, top_rail_height=0.15,
                       slat_fill=0.6, has_bottom_rail=True)
    parts.append(make_part("seat_surface", 0.91, 0.121, 0.787, -0.003, 0.015, 0.06))
    return parts
