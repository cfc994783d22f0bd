from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs with aprons and an H stretcher.
    base_cf = group_parts(parts_in_shape, [0, 1, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12])
    base = four_leg_base_with_aprons(base_cf, leg_width=0.08, leg_depth=0.12, apron_height=0.15, stretcher_style="h", stretcher_height=0.2)
    top = make_part("top_surface", 1.3, 0.043, 0.849, 0.0, 0.608, 0.0)
    return base + [top]
