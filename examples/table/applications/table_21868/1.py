from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs, aprons and an H stretcher whose middle bar is a wide board.
    parts = []
    parts += four_leg_base_with_aprons(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]), leg_width=0.06, leg_depth=0.09, apron_height=0.13, stretcher_style="h", stretcher_height=0.22)
    parts.append(make_part("top_surface", 1.362, 0.029, 1.05, 0.0, 0.496, 0.0))
    return parts
