from library import *


def program() -> List[Part]:
    # lamp_a02: floor lamp: three-tier base, three-piece pole, open drum shade with a spider
    # frames in the normalised coordinates of shapes/lamp_a02.json
    base_cf = CoordFrame(0.3354, 0.0592, 0.3354, 0.0, -0.9175, 0.0)
    base = stacked_base(base_cf, num_tiers=3, taper=0.5)
    pole_cf = CoordFrame(0.0345, 1.4799, 0.0345, 0.0, -0.148, 0.0)
    pole = segmented_pole(pole_cf, num_segments=3, segment_width=0.45, collar_height=0.02)
    head_cf = CoordFrame(0.4538, 0.3552, 0.4538, 0.0, 0.7695, 0.0)
    head = shade_with_bulb(head_cf, shade_height=1.0, bulb_width=0.25, shade_style="open")
    return base + pole + head
