from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs joined by aprons under the top.
    base = four_leg_base_with_aprons(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6]), leg_width=0.04, leg_depth=0.12, apron_height=0.15, stretcher_style="none")
    top = make_part("top_surface", 1.767, 0.025, 0.59, -0.002, 0.345, 0.002)
    return base + [top]
