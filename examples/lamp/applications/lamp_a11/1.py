from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Chandelier with four arms; arms look thick.
    canopy = make_part("lamp_base_part", 0.307, 0.066, 0.307, 0.0, 0.658, 0.0)
    chain_cf = group_parts(parts_in_shape, [1, 2, 3])
    chain = hanging_chain(chain_cf, num_links=3, link_thickness=0.24)
    arms_cf = group_parts(parts_in_shape, [4, 5, 6, 7, 8, 9, 10, 11, 12])
    arms = chandelier_arms(arms_cf, num_arms=4, hub_width=0.17, arm_height=0.22, bulb_width=0.12)
    return [canopy] + chain + arms
