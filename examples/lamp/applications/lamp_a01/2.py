from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Standing lamp. Shade and bulb are explained directly as boxes.
    base_cf = group_parts(parts_in_shape, [0, 1])
    base = stacked_base(base_cf, num_tiers=2, taper=0.4)
    pole_cf = group_parts(parts_in_shape, [2, 3, 4])
    pole = segmented_pole(pole_cf)
    shade = make_part("lamp_shade", 0.433, 0.346, 0.433, 0.0, 0.779, 0.0)
    bulb = make_part("light_bulb", 0.13, 0.173, 0.13, 0.0, 0.692, 0.0)
    return base + pole + [shade, bulb]
