from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Table candelabra: two-tier base, stem with a collar, three arms each carrying a candle bulb.
    parts = []
    parts += stacked_base(group_parts(parts_in_shape, [0, 1]), num_tiers=2, taper=0.4)
    parts += segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.5, collar_height=0.05)
    parts += chandelier_arms(group_parts(parts_in_shape, [5, 6, 7, 8, 9, 10, 11]), num_arms=3, hub_width=0.1, arm_height=0.15, bulb_width=0.12)
    return parts
