from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs with aprons.
    parts = []
    parts += four_leg_base_with_aprons(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8]), leg_width=0.04, leg_depth=0.1, apron_height=0.05, stretcher_style="none")
    parts.append(make_part("top_surface", 1.415, 0.279, 0.457, 0.0, 0.529, 0.002))
    return parts
