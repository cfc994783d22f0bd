from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Five-arm chandelier on a two-link chain under a small canopy.
    canopy = make_part("lamp_base_part", 0.231, 0.039, 0.231, 0.0, 0.501, -0.068)
    chain_cf = group_parts(parts_in_shape, [1, 2])
    chain = hanging_chain(chain_cf, num_links=2, link_thickness=0.5)
    arms_cf = group_parts(parts_in_shape, [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13])
    arms = chandelier_arms(arms_cf, num_arms=5, hub_width=0.12, arm_height=0.1, bulb_width=0.12)
    return [canopy] + chain + arms
