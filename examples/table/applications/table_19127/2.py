from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Trestle base with bearers and a stretcher between the ends.
    parts = []
    parts += trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8]), foot_height=0.05, upright_width=0.04, upright_depth=0.1, upright_style="double", has_top_bearers=True, has_stretcher=True)
    parts.append(make_part("top_surface", 1.415, 0.279, 0.457, 0.0, 0.529, 0.002))
    return parts
