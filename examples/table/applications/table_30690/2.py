from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # No library base has full-depth end panels on runners under a block; every part is given explicitly.
    parts = []
    parts.append(make_part("top_surface", 1.657, 0.286, 0.878, 0.0, 0.095, 0.0))
    parts.append(make_part("base_connector", 1.303, 0.16, 0.689, -0.012, -0.129, -0.019))
    parts.append(make_part("leg", 0.246, 0.163, 0.878, -0.709, -0.131, 0.0))
    parts.append(make_part("base_runner", 0.082, 0.069, 0.878, -0.826, -0.203, 0.0))
    parts.append(make_part("leg", 0.246, 0.163, 0.878, 0.709, -0.131, 0.0))
    parts.append(make_part("base_runner", 0.082, 0.069, 0.878, 0.826, -0.203, 0.0))
    return parts
