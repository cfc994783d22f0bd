from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two simple trestles under the top.
    parts = []
    parts += trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4]), foot_height=0.08, upright_width=0.1, upright_depth=0.3, upright_style="single", has_top_bearers=False, has_stretcher=False)
    parts.append(make_part("top_surface", 1.64, 0.075, 0.849, 0.0, 0.346, 0.0))
    return parts
