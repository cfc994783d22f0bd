from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pendant lamp: canopy, long chain (8 links), open drum shade with spider and bulb.
    canopy = make_part("lamp_base_part", 0.283, 0.061, 0.283, 0.0, 0.869, 0.0)
    chain_cf = group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8])
    chain = hanging_chain(chain_cf, num_links=8, link_thickness=0.4)
    head_cf = group_parts(parts_in_shape, [9, 10, 11, 12, 13, 14])
    head = shade_with_bulb(head_cf, shade_height=0.85, bulb_width=0.3, shade_style="open")
    return [canopy] + chain + head
