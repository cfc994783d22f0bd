from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Floor lamp: two-tier base at the bottom, a two-piece pole with a collar, drum shade on top with the bulb inside.
    base = stacked_base(group_parts(parts_in_shape, [0, 1]), num_tiers=2, taper=0.4)
    pole = segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.5, collar_height=0.03)
    head = shade_with_bulb(group_parts(parts_in_shape, [5, 6]), shade_height=1.0, bulb_width=0.3, shade_style="solid")
    return base + pole + head
