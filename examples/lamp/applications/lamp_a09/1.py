from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pendant with a drum shade.
    canopy = make_part("lamp_base_part", 0.283, 0.061, 0.283, 0.0, 0.869, 0.0)
    chain = hanging_chain(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8]), num_links=8, link_thickness=0.34)
    head = shade_with_bulb(group_parts(parts_in_shape, [9, 10, 11, 12, 13, 14]), shade_height=0.81, bulb_width=0.33, shade_style="open")
    return [canopy] + chain + head
