from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Floor lamp with a three-tier base, a three-segment pole and an open drum shade
    # (four walls + spider bar) around the bulb.
    parts = []
    parts += stacked_base(group_parts(parts_in_shape, [0, 1, 2]), num_tiers=3, taper=0.5)
    parts += segmented_pole(group_parts(parts_in_shape, [3, 4, 5, 6, 7]), num_segments=3, segment_width=0.45, collar_height=0.02)
    # open shade: parts 9-12 are the walls, 13 is the bulb
    parts += shade_with_bulb(group_parts(parts_in_shape, [8, 9, 10, 11, 12, 13]), shade_height=1.0, bulb_width=0.25, shade_style="open")
    return parts
