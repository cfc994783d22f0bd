from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Desk lamp with a three-tier base, a three-piece neck, a long arm and an open shade.
    base_cf = group_parts(parts_in_shape, [0, 1, 2])
    base = stacked_base(base_cf, num_tiers=3, taper=0.5)
    pole_cf = group_parts(parts_in_shape, [3, 4, 5, 6, 7])
    pole = segmented_pole(pole_cf, num_segments=3, segment_width=0.5, collar_height=0.04)
    arm = make_part("lamp_arm", 0.073, 0.073, 0.98, 0.0, 0.708, 0.119)
    head_cf = group_parts(parts_in_shape, [9, 10, 11, 12, 13, 14])
    head = shade_with_bulb(head_cf, shade_height=0.8, bulb_width=0.3, shade_style="open")
    return base + pole + [arm] + head
