from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs, aprons and H stretcher under the top.
    base = four_leg_base_with_aprons(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]), leg_width=0.06, leg_depth=0.06, apron_height=0.12, stretcher_style="h", stretcher_height=0.2)
    top = make_part("top_surface", 1.321, 0.039, 1.331, 0.0, 0.329, 0.0)
    return base + [top]
