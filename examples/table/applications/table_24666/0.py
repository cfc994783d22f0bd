from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Trestle table: a foot runner and one upright at each end.
    trestle_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    trestles = trestle_base(trestle_cf, foot_height=0.04, upright_width=0.05, upright_depth=0.13, upright_style="single", has_top_bearers=False, has_stretcher=False)
    top = make_part("top_surface", 1.64, 0.075, 0.849, 0.0, 0.346, 0.0)
    return trestles + [top]
