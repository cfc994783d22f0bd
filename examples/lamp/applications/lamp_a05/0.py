from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Desk lamp: small base, upright neck, horizontal arm reaching forward, head hanging from the arm tip.
    parts = []
    parts += stacked_base(group_parts(parts_in_shape, [0, 1]), num_tiers=2, taper=0.3)
    parts += segmented_pole(group_parts(parts_in_shape, [2, 3, 4]), num_segments=2, segment_width=0.6, collar_height=0.05)
    parts.append(make_part("lamp_arm", 0.072, 0.072, 1.009, 0.0, 0.685, 0.126))
    # short shade, the bulb hangs below it
    parts += shade_with_bulb(group_parts(parts_in_shape, [6, 7]), shade_height=0.7, bulb_width=0.4, shade_style="solid")
    return parts
