from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs with only left and right rails: no library function has this layout, so the parts are explicit.
    parts = []
    parts.append(make_part("top_surface", 1.767, 0.025, 0.59, -0.002, 0.345, 0.002))
    parts.append(make_part("leg", 0.064, 0.613, 0.071, -0.847, -0.051, -0.26))
    parts.append(make_part("base_connector", 0.064, 0.104, 0.593, -0.847, 0.305, 0.0))
    parts.append(make_part("leg", 0.064, 0.613, 0.071, -0.847, -0.051, 0.26))
    parts.append(make_part("leg", 0.064, 0.613, 0.071, 0.854, -0.051, -0.26))
    parts.append(make_part("base_connector", 0.064, 0.104, 0.593, 0.854, 0.305, 0.0))
    parts.append(make_part("leg", 0.064, 0.613, 0.071, 0.854, -0.051, 0.26))
    return parts
