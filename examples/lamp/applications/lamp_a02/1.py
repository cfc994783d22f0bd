from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Floor lamp: stepped base, jointed pole, shade with bulb.
    base_cf = group_parts(parts_in_shape, [0, 1, 2])
    base = stacked_base(base_cf, num_tiers=3, taper=0.5)
    pole_cf = group_parts(parts_in_shape, [3, 4, 5, 6, 7])
    pole = segmented_pole(pole_cf, num_segments=3, segment_width=0.45, collar_height=0.02)
    head_cf = group_parts(parts_in_shape, [8, 9, 10, 11, 12, 13])
    head = shade_with_bulb(head_cf, shade_height=1.0, bulb_width=0.3, shade_style="solid")
    return base + pole + head
