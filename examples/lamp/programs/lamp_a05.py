from library import *


def program() -> List[Part]:
    # lamp_a05: desk lamp: small two-tier base, neck, forward arm, head hanging from the arm
    # frames in the normalised coordinates of shapes/lamp_a05.json
    base_cf = CoordFrame(0.5765, 0.1081, 0.5765, 0.0, -0.6666, -0.3423)
    base = stacked_base(base_cf, num_tiers=2, taper=0.3)
    pole_cf = CoordFrame(0.0721, 1.2611, 0.0721, 0.0, 0.018, -0.3423)
    pole = segmented_pole(pole_cf, num_segments=2, segment_width=0.6, collar_height=0.05)
    arm = make_part("lamp_arm", 0.0721, 0.0721, 1.0089, 0.0, 0.6846, 0.1261)
    head_cf = CoordFrame(0.4324, 0.3603, 0.4324, 0.0, 0.4684, 0.4144)
    head = shade_with_bulb(head_cf, shade_height=0.7, bulb_width=0.4, shade_style="solid")
    return base + pole + [arm] + head
