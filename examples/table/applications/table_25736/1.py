from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Trestle table: foot runners with one centred upright each.
    trestle_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    trestles = trestle_base(trestle_cf, foot_height=0.06, upright_width=0.07, upright_depth=0.22, upright_style="single", has_top_bearers=False, has_stretcher=False)
    top = make_part("top_surface", 1.704, 0.092, 0.68, 0.0, 0.352, 0.0)
    return trestles + [top]
