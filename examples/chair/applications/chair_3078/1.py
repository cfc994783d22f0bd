from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # H-stretcher base: two side bars and one cross bar.
    base = four_leg_base(group_parts(parts_in_shape, [2, 3, 4, 5, 6, 7, 8]), leg_width=0.13, leg_depth=0.09, stretcher_style="h",
                         stretcher_height=0.5, stretcher_thickness=0.04)
    return base + [make_part("seat_surface", 0.628, 0.177, 0.553, 0.0, 0.227, 0.093), make_part("back_surface", 0.628, 0.733, 0.189, 0.0, 0.508, -0.275)]
