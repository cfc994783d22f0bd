from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Base: the seat support sits on the four legs, so treat them as one base.
    base = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5]), leg_width=0.13, leg_depth=0.3, stretcher_style="none")
    back = make_part("back_surface", 0.677, 0.87, 0.111, -0.002, 0.345, -0.47)
    return base + [back]
