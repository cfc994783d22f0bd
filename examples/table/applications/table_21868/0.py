from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs with aprons under the top; the low stretchers and the board between them are separate.
    parts = []
    parts += four_leg_base_with_aprons(group_parts(parts_in_shape, [2, 3, 4, 6, 7, 8, 10, 11]), leg_width=0.06, leg_depth=0.09, apron_height=0.13, stretcher_style="none")
    parts.append(make_part("top_surface", 1.362, 0.029, 1.05, 0.0, 0.496, 0.0))
    parts.append(make_part("base_stretcher", 1.253, 0.031, 0.275, 0.0, -0.283, -0.053))
    parts.append(make_part("base_stretcher", 0.078, 0.03, 0.681, -0.587, -0.285, -0.057))
    parts.append(make_part("base_stretcher", 0.078, 0.03, 0.681, 0.587, -0.285, -0.057))
    return parts
