from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Floor lamp on an oblong base; the shade covers the upper 3/4 of the head and the bulb sticks out below.
    base_cf = group_parts(parts_in_shape, [0, 1])
    base = stacked_base(base_cf, num_tiers=2, taper=0.3)
    pole_cf = group_parts(parts_in_shape, [2, 3, 4])
    pole = segmented_pole(pole_cf, num_segments=2, segment_width=0.6, collar_height=0.04)
    head_cf = group_parts(parts_in_shape, [5, 6])
    head = shade_with_bulb(head_cf, shade_height=0.75, bulb_width=0.35, shade_style="solid")
    return base + pole + head
