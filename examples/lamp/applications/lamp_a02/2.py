from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Tall floor lamp. The pole seems to have two long segments.
    base = stacked_base(group_parts(parts_in_shape, [0, 1, 2]), num_tiers=3, taper=0.4)
    pole = segmented_pole(group_parts(parts_in_shape, [3, 4, 5, 6, 7]), num_segments=2, segment_width=0.45, collar_height=0.02)
    head = shade_with_bulb(group_parts(parts_in_shape, [8, 9, 10, 11, 12, 13]), shade_height=1.0, bulb_width=0.25, shade_style="open")
    return base + pole + head
