from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Chandelier with four arms.
    canopy = make_part("lamp_base_part", 0.231, 0.039, 0.231, 0.0, 0.501, -0.068)
    chain = hanging_chain(group_parts(parts_in_shape, [1, 2]), num_links=2, link_thickness=0.5)
    arms = chandelier_arms(group_parts(parts_in_shape, [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]), num_arms=4, hub_width=0.12, arm_height=0.1, bulb_width=0.12)
    return [canopy] + chain + arms
