from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pendant: the canopy is counted as the first link of the chain.
    chain_cf = group_parts(parts_in_shape, [0, 1, 2, 3, 4, 5])
    chain = hanging_chain(chain_cf, num_links=6, link_thickness=0.3)
    head_cf = group_parts(parts_in_shape, [6, 7])
    head = shade_with_bulb(head_cf, shade_height=0.6, bulb_width=0.35, shade_style="solid")
    return chain + head
