from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Lamp with a rectangular two-step base, a slim pole and a box shade.
    parts = []
    parts += stacked_base(group_parts(parts_in_shape, [0, 1]), num_tiers=2, taper=0.36)
    parts += segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.6, collar_height=0.04)
    parts += shade_with_bulb(group_parts(parts_in_shape, [5, 6]), shade_height=0.7, bulb_width=0.32, shade_style="solid")
    return parts
