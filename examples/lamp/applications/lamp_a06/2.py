from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Desk lamp. The base tiers are written out as boxes.
    parts = []
    parts.append(make_part("lamp_base_part", 0.548, 0.046, 0.548, 0.0, -0.722, -0.335))
    parts.append(make_part("lamp_base_part", 0.411, 0.046, 0.411, 0.0, -0.676, -0.335))
    parts.append(make_part("lamp_base_part", 0.274, 0.046, 0.274, 0.0, -0.63, -0.335))
    parts += segmented_pole(group_parts(parts_in_shape, [3, 4, 5, 6, 7]), num_segments=3, segment_width=0.5)
    parts.append(make_part("lamp_arm", 0.073, 0.073, 0.98, 0.0, 0.708, 0.119))
    parts += shade_with_bulb(group_parts(parts_in_shape, [9, 10, 11, 12, 13, 14]), shade_height=0.8, bulb_width=0.3, shade_style="open")
    return parts
