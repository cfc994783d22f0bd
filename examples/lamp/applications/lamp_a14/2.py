from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Candelabra with four candle arms; the base is two plain boxes.
    base_tier = make_part("lamp_base_part", 0.492, 0.037, 0.492, 0.0, -0.731, -0.13)
    base_tier_2 = make_part("lamp_base_part", 0.295, 0.037, 0.295, 0.0, -0.695, -0.13)
    pole = segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.5, collar_height=0.05)
    arms = chandelier_arms(group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10, 11]), num_arms=4, hub_width=0.1, arm_height=0.15, bulb_width=0.12)
    return [base_tier, base_tier_2] + pole + arms
