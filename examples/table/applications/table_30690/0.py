from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Low trestle table: runners, wide end supports and a stretcher block under the top.
    trestle_cf = group_parts(parts_in_shape, [1, 2, 3, 4, 5])
    trestles = trestle_base(trestle_cf, foot_height=0.2, upright_width=0.09, upright_depth=0.45, upright_style="single", has_top_bearers=False, has_stretcher=True)
    top = make_part("top_surface", 1.657, 0.286, 0.878, 0.0, 0.095, 0.0)
    return trestles + [top]
