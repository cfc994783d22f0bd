from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four-leg table with aprons.
    base_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    base = four_leg_base_with_aprons(base_cf, leg_width=0.09, leg_depth=0.11, apron_height=0.1, stretcher_style="none")
    top = make_part("top_surface", 1.436, 0.115, 1.089, 0.0, 0.376, 0.0)
    return base + [top]
