from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Trestles at the two ends (runner and two legs each); the middle support is listed separately.
    parts = []
    parts += trestle_base(group_parts(parts_in_shape, [4, 5, 6, 7, 8, 9]), foot_height=0.15, upright_width=0.03, upright_depth=0.25, upright_style="double", has_top_bearers=False, has_stretcher=False)
    parts.append(make_part("top_surface", 1.61, 0.042, 1.074, 0.0, 0.232, 0.0))
    parts.append(make_part("leg", 0.08, 0.409, 0.078, -0.003, 0.006, -0.127))
    parts.append(make_part("base_runner", 0.065, 0.083, 0.778, 0.0, -0.212, 0.0))
    parts.append(make_part("leg", 0.08, 0.409, 0.078, -0.003, 0.006, 0.127))
    return parts
