from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Candelabra.
    base_cf = group_parts(parts_in_shape, [0, 1])
    base = stacked_base(base_cf, num_tiers=2, taper=0.5)
    pole_cf = group_parts(parts_in_shape, [2, 3, 4])
    pole = segmented_pole(pole_cf, num_segments=2, segment_width=0.5, collar_height=0.05)
    arms_cf = group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10, 11])
    arms = chandelier_arms(arms_cf, num_arms=3, hub_width=0.1, arm_height=0.12, bulb_width=0.12)
    return base + pole + arms
