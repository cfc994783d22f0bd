from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Table lamp: two-tier base, short neck with one collar, large shade with the bulb inside.
    base = stacked_base(group_parts(parts_in_shape, [0, 1]), num_tiers=2, taper=0.5)
    pole = segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.5, collar_height=0.06)
    head = shade_with_bulb(group_parts(parts_in_shape, [5, 6]), shade_height=1.0, bulb_width=0.35, shade_style="solid")
    return base + pole + head
