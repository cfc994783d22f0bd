from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Large chandelier: count the arm pieces (12 of them).
    chain_cf = group_parts(parts_in_shape, [0, 1, 2])
    chain = hanging_chain(chain_cf, num_links=3, link_thickness=0.3)
    arms_cf = group_parts(parts_in_shape, [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15])
    arms = chandelier_arms(arms_cf, num_arms=12, hub_width=0.1, arm_height=0.1, bulb_width=0.1)
    return chain + arms
