from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Chunky four-legged chair: legs, a thin seat cushion on a seat block, solid back.
    base = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.23, leg_depth=0.16, stretcher_style="none")
    seat_parts = seat(group_parts(parts_in_shape, [5, 6]), surface_thickness=0.21, support_style="slab")
    back = make_part("back_surface", 0.822, 0.935, 0.179, -0.003, 0.34, -0.33)
    return base + seat_parts + [back]
