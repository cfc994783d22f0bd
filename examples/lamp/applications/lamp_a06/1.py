from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Desk lamp, open shade with a visible bulb. Bulb looks big.
    base = stacked_base(group_parts(parts_in_shape, [0, 1, 2]), num_tiers=3, taper=0.25)
    pole = segmented_pole(group_parts(parts_in_shape, [3, 4, 5, 6, 7]), num_segments=3, segment_width=0.5, collar_height=0.04)
    arm = make_part("lamp_arm", 0.073, 0.073, 0.98, 0.0, 0.708, 0.119)
    head = shade_with_bulb(group_parts(parts_in_shape, [9, 10, 11, 12, 13, 14]), shade_height=0.8, bulb_width=0.51, shade_style="open")
    return base + pole + [arm] + head
