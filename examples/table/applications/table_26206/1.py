from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Panel trestles with a top bearer on each.
    trestle_cf = group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6])
    trestles = trestle_base(trestle_cf, foot_height=0.05, upright_width=0.04, upright_depth=0.45, upright_style="single", has_top_bearers=True, has_stretcher=False)
    top = make_part("top_surface", 1.238, 0.025, 0.99, 0.0, 0.597, 0.0)
    return trestles + [top]
