from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Classic four-leg base with aprons.
    base_cf = group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6])
    base = four_leg_base_with_aprons(base_cf, leg_width=0.03, leg_depth=0.04, apron_height=0.04, stretcher_style="none")
    top = make_part("top_surface", 1.18, 0.058, 1.18, 0.0, 0.522, 0.0)
    return base + [top]
