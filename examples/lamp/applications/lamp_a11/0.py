from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Chandelier: canopy, short chain, four arms in a cross with an upright bulb on each arm.
    parts = []
    parts.append(make_part("lamp_base_part", 0.307, 0.066, 0.307, 0.0, 0.658, 0.0))
    parts += hanging_chain(group_parts(parts_in_shape, [1, 2, 3]), num_links=3, link_thickness=0.4)
    parts += chandelier_arms(group_parts(parts_in_shape, [4, 5, 6, 7, 8, 9, 10, 11, 12]), num_arms=4, hub_width=0.12, arm_height=0.12, bulb_width=0.12)
    return parts
