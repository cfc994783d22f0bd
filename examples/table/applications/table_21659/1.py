from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two trestles with two legs each, joined by a stretcher.
    trestles = trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7]), foot_height=0.08, upright_width=0.06, upright_depth=0.13, upright_style="double", has_top_bearers=False, has_stretcher=True)
    top = make_part("top_surface", 1.666, 0.045, 0.836, 0.0, 0.34, 0.0)
    return trestles + [top]
