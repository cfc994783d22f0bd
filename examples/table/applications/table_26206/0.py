from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two panel trestles on runners; the inner panels are separate parts.
    parts = []
    parts += trestle_base(group_parts(parts_in_shape, [1, 2, 4, 5]), foot_height=0.04, upright_width=0.04, upright_depth=0.77, upright_style="single", has_top_bearers=False, has_stretcher=False)
    parts.append(make_part("top_surface", 1.238, 0.025, 0.99, 0.0, 0.597, 0.0))
    parts.append(make_part("base_connector", 0.036, 0.786, 0.644, -0.48, 0.218, -0.022))
    parts.append(make_part("base_connector", 0.036, 0.786, 0.644, 0.48, 0.218, -0.022))
    return parts
