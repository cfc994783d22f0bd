from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Desk lamp. The arm is the last segment of the pole.
    base_cf = group_parts(parts_in_shape, [0, 1])
    base = stacked_base(base_cf, num_tiers=2, taper=0.3)
    pole_cf = group_parts(parts_in_shape, [2, 3, 4, 5])
    pole = segmented_pole(pole_cf, num_segments=3, segment_width=0.6, collar_height=0.05)
    head_cf = group_parts(parts_in_shape, [6, 7])
    head = shade_with_bulb(head_cf, shade_height=0.7, bulb_width=0.4, shade_style="solid")
    return base + pole + head
