from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pendant lamp hanging on a chain of four links.
    canopy = make_part("lamp_base_part", 0.373, 0.062, 0.373, 0.0, 0.933, 0.0)
    chain = hanging_chain(group_parts(parts_in_shape, [1, 2, 3, 4, 5]), num_links=4, link_thickness=0.3)
    head = shade_with_bulb(group_parts(parts_in_shape, [6, 7]), shade_height=0.72, bulb_width=0.35, shade_style="solid")
    return [canopy] + chain + head
