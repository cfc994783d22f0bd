from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Six-arm chandelier hanging from a three-link chain (no canopy).
    chain = hanging_chain(group_parts(parts_in_shape, [0, 1, 2]), num_links=3, link_thickness=0.3)
    arms = chandelier_arms(group_parts(parts_in_shape, [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]), num_arms=6, hub_width=0.1, arm_height=0.1, bulb_width=0.1)
    return chain + arms
