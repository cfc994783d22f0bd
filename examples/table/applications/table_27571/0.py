from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four sturdy legs with deep aprons (the top frame) and a ring of stretchers near the floor.
    parts = []
    parts += four_leg_base_with_aprons(group_parts(parts_in_shape, [0, 1, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]), leg_width=0.08, leg_depth=0.13, apron_height=0.16, stretcher_style="box", stretcher_height=0.19)
    parts.append(make_part("top_surface", 1.3, 0.043, 0.849, 0.0, 0.608, 0.0))
    return parts
