from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Floor lamp. Shade is a single box; the bulb is modelled separately.
    base = stacked_base(group_parts(parts_in_shape, [0, 1]), num_tiers=2, taper=0.3)
    pole = segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.6, collar_height=0.04)
    head = shade_with_bulb(group_parts(parts_in_shape, [5]), shade_height=0.75, bulb_width=0.35, shade_style="solid")
    bulb = make_part("light_bulb", 0.139, 0.292, 0.123, 0.0, 0.643, 0.0)
    return base + pole + head + [bulb]
