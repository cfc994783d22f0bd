from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Seat with an apron underneath, four wide legs.
    parts = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.23, leg_depth=0.16, stretcher_style="none")
    parts += seat(group_parts(parts_in_shape, [5, 6]), surface_thickness=0.25, support_style="apron", rail_width=0.08)
    parts.append(make_part("back_surface", 0.822, 0.935, 0.179, -0.003, 0.34, -0.33))
    return parts
