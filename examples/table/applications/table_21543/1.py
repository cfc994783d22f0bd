from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Trestle base with a stretcher.
    parts = []
    parts += trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 7, 8, 9]), foot_height=0.15, upright_width=0.04, upright_depth=0.2, upright_style="double", has_top_bearers=False, has_stretcher=True)
    parts.append(make_part("top_surface", 1.61, 0.042, 1.074, 0.0, 0.232, 0.0))
    return parts
