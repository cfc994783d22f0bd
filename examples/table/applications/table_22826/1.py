from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two trestles: pairs of legs under a bearer at each end.
    trestles = trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6]), foot_height=0.15, upright_width=0.04, upright_depth=0.12, upright_style="double", has_top_bearers=True, has_stretcher=False)
    top = make_part("top_surface", 1.767, 0.025, 0.59, -0.002, 0.345, 0.002)
    return trestles + [top]
