from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Table lamp; the shade is the upper half of the head.
    base_cf = group_parts(parts_in_shape, [0, 1])
    base = stacked_base(base_cf, num_tiers=2, taper=0.0)
    pole_cf = group_parts(parts_in_shape, [2, 3, 4])
    pole = segmented_pole(pole_cf, num_segments=2, segment_width=0.5, collar_height=0.06)
    head_cf = group_parts(parts_in_shape, [5, 6])
    head = shade_with_bulb(head_cf, shade_height=0.5, bulb_width=0.35, shade_style="solid")
    return base + pole + head
