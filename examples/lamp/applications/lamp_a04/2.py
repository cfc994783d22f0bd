from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Floor lamp. The top tier of the base is treated as the foot of the pole.
    base_cf = group_parts(parts_in_shape, [0, 1, 2])
    base = stacked_base(base_cf, num_tiers=3, taper=0.6)
    pole_cf = group_parts(parts_in_shape, [3, 4, 5, 6, 7, 8, 9, 10])
    pole = segmented_pole(pole_cf, num_segments=4, segment_width=0.5, collar_height=0.03)
    head_cf = group_parts(parts_in_shape, [11, 12])
    head = shade_with_bulb(head_cf, shade_height=0.9, bulb_width=0.3, shade_style="solid")
    return base + pole + head
