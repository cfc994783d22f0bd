from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two trestles with two legs each and a stretcher.
    parts = []
    parts += trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7]), foot_height=0.04, upright_width=0.02, upright_depth=0.04, upright_style="double", has_top_bearers=False, has_stretcher=True)
    parts.append(make_part("top_surface", 1.608, 0.059, 0.833, 0.0, 0.395, 0.0))
    return parts
