from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pendant lamp with an open shade.
    parts = []
    parts += hanging_chain(group_parts(parts_in_shape, [0, 1, 2]), num_links=3, link_thickness=0.35)
    parts += shade_with_bulb(group_parts(parts_in_shape, [3, 4]), shade_height=0.8, bulb_width=0.4, shade_style="open")
    return parts
