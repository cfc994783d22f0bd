from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Trestle table with a foot and a single post at each end.
    trestles = trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4]), foot_height=0.1, upright_width=0.15, upright_depth=0.45, upright_style="single", has_top_bearers=False, has_stretcher=False)
    top = make_part("top_surface", 1.704, 0.092, 0.68, 0.0, 0.352, 0.0)
    return trestles + [top]
