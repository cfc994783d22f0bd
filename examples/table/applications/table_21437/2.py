from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Plain table: four legs and a top, no aprons; the library has no bare-leg base, so all parts are explicit.
    parts = []
    parts.append(make_part("top_surface", 1.436, 0.115, 1.089, 0.0, 0.376, 0.0))
    parts.append(make_part("leg", 0.124, 0.751, 0.124, -0.636, -0.058, -0.463))
    parts.append(make_part("leg", 0.124, 0.751, 0.124, -0.636, -0.058, 0.463))
    parts.append(make_part("leg", 0.124, 0.751, 0.124, 0.636, -0.058, -0.463))
    parts.append(make_part("leg", 0.124, 0.751, 0.124, 0.636, -0.058, 0.463))
    return parts
