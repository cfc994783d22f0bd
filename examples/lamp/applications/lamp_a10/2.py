from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Simple pendant.
    chain_cf = group_parts(parts_in_shape, [0, 1, 2])
    chain = hanging_chain(chain_cf)
    head_cf = group_parts(parts_in_shape, [3, 4])
    head = shade_with_bulb(head_cf, shade_height=0.8, bulb_width=0.4, shade_style="solid")
    return chain + head
