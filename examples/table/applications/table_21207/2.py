from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs with aprons.
    base_cf = group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8])
    base = four_leg_base_with_aprons(base_cf, leg_width=0.05, leg_depth=0.15, apron_height=0.1, stretcher_style="none")
    top = make_part("top_surface", 1.869, 0.049, 0.501, 0.0, 0.228, 0.0)
    return base + [top]
