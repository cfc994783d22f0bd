from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Long console: four thin legs, the top frame acts as the aprons, and a box of low stretchers.
    parts = []
    parts += four_leg_base_with_aprons(group_parts(parts_in_shape, [0, 1, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]), leg_width=0.02, leg_depth=0.09, apron_height=0.05, stretcher_style="box", stretcher_height=0.21)
    parts.append(make_part("top_surface", 1.643, 0.028, 0.41, 0.002, 0.509, 0.002))
    return parts
