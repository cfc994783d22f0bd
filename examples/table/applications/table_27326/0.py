from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four slim legs with aprons and an H stretcher.
    base = four_leg_base_with_aprons(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7]), leg_width=0.02, leg_depth=0.04, apron_height=0.1, stretcher_style="h", stretcher_height=0.17)
    top = make_part("top_surface", 1.608, 0.059, 0.833, 0.0, 0.395, 0.0)
    return base + [top]
