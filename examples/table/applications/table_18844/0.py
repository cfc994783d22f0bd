from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs with aprons and an H stretcher.
    base_cf = group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7])
    base = four_leg_base_with_aprons(base_cf, leg_width=0.05, leg_depth=0.11, apron_height=0.1, stretcher_style="h", stretcher_height=0.18)
    top = make_part("top_surface", 1.519, 0.093, 0.813, 0.0, 0.462, 0.0)
    return base + [top]
