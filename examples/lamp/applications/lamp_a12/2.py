from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Chandelier (five arms), canopy as a plain box.
    parts = []
    parts.append(make_part("lamp_base_part", 0.231, 0.039, 0.231, 0.0, 0.501, -0.068))
    parts += hanging_chain(group_parts(parts_in_shape, [1, 2]), num_links=2)
    parts += chandelier_arms(group_parts(parts_in_shape, [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]), num_arms=5, hub_width=0.12, arm_height=0.12, bulb_width=0.11)
    return parts
