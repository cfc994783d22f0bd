from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Chandelier. Hub and arms come from the library; the candles are written out separately.
    canopy = make_part("lamp_base_part", 0.307, 0.066, 0.307, 0.0, 0.658, 0.0)
    chain = hanging_chain(group_parts(parts_in_shape, [1, 2, 3]), num_links=3, link_thickness=0.4)
    arms = chandelier_arms(group_parts(parts_in_shape, [4, 5, 6, 7, 8]), num_arms=4, hub_width=0.12, arm_height=0.12, bulb_width=0.12)
    bulb = make_part("light_bulb", 0.184, 0.579, 0.184, 0.0, -0.322, 0.675)
    bulb_2 = make_part("light_bulb", 0.184, 0.579, 0.184, 0.675, -0.322, 0.0)
    bulb_3 = make_part("light_bulb", 0.184, 0.579, 0.184, 0.0, -0.322, -0.675)
    bulb_4 = make_part("light_bulb", 0.184, 0.579, 0.184, -0.675, -0.322, 0.0)
    return [canopy] + chain + arms + [bulb, bulb_2, bulb_3, bulb_4]
