from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs with aprons and an H stretcher.
    base = four_leg_base_with_aprons(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7]), leg_width=0.06, leg_depth=0.11, apron_height=0.1, stretcher_style="h", stretcher_height=0.38)
    top = make_part("top_surface", 1.666, 0.045, 0.836, 0.0, 0.34, 0.0)
    return base + [top]
