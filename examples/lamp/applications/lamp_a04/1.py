from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Floor lamp with a tiered base (3 tiers) and a long segmented pole.
    parts = []
    parts += stacked_base(group_parts(parts_in_shape, [0, 1, 2, 3]), num_tiers=3, taper=0.6)
    parts += segmented_pole(group_parts(parts_in_shape, [4, 5, 6, 7, 8, 9, 10]), num_segments=4, segment_width=0.5, collar_height=0.03)
    parts += shade_with_bulb(group_parts(parts_in_shape, [11, 12]), shade_height=0.9, bulb_width=0.3, shade_style="solid")
    return parts
