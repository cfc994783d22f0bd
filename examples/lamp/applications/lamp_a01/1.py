from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Floor lamp (base, pole, shade). The base looks fairly flat, so only a slight taper.
    parts = []
    parts += stacked_base(group_parts(parts_in_shape, [0, 1]), num_tiers=2, taper=0.24)
    parts += segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.65, collar_height=0.05)
    parts += shade_with_bulb(group_parts(parts_in_shape, [5, 6]), shade_height=1.0, bulb_width=0.3, shade_style="solid")
    return parts
