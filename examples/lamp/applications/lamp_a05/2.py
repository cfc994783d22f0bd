from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Task lamp: base + neck + arm + shade.
    base = stacked_base(group_parts(parts_in_shape, [0, 1]), num_tiers=2, taper=0.3)
    pole = segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.6, collar_height=0.04)
    arm = make_part("lamp_arm", 0.072, 0.072, 1.009, 0.0, 0.685, 0.126)
    head = shade_with_bulb(group_parts(parts_in_shape, [6, 7]), shade_height=0.77, bulb_width=0.36, shade_style="solid")
    return base + pole + [arm] + head
