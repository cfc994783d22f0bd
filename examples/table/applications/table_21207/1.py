from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Trestle ends: a runner and two legs at each end.
    trestle_cf = group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8])
    trestles = trestle_base(trestle_cf, foot_height=0.1, upright_width=0.05, upright_depth=0.3, upright_style="double", has_top_bearers=False, has_stretcher=False)
    top = make_part("top_surface", 1.869, 0.049, 0.501, 0.0, 0.228, 0.0)
    return trestles + [top]
