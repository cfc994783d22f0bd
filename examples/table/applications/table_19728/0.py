from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two trestles: a runner along each side with a leg at either end.
    parts = []
    parts += trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6]), foot_height=0.04, upright_width=0.03, upright_depth=0.05, upright_style="double", has_top_bearers=False, has_stretcher=False)
    parts.append(make_part("top_surface", 1.18, 0.058, 1.18, 0.0, 0.522, 0.0))
    return parts
