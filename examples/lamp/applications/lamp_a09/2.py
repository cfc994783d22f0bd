from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pendant lamp. Last chain link is the socket holder, kept as a separate box.
    parts = []
    parts.append(make_part("lamp_base_part", 0.283, 0.061, 0.283, 0.0, 0.869, 0.0))
    parts += hanging_chain(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7]), num_links=8, link_thickness=0.4)
    parts.append(make_part("chain", 0.02, 0.152, 0.051, 0.0, -0.298, 0.0))
    parts += shade_with_bulb(group_parts(parts_in_shape, [9, 10, 11, 12, 13, 14]), shade_height=0.85, bulb_width=0.3, shade_style="open")
    return parts
