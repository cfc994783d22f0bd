from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Side stretchers sit half-way up the legs, which no library function produces; explicit parts.
    return [
        make_part("top_surface", 1.18, 0.058, 1.18, 0.0, 0.522, 0.0),
        make_part("leg", 0.032, 1.043, 0.052, -0.537, -0.03, -0.526),
        make_part("base_stretcher", 0.032, 0.037, 1.021, -0.537, -0.269, 0.002),
        make_part("leg", 0.032, 1.043, 0.052, -0.537, -0.03, 0.526),
        make_part("leg", 0.032, 1.043, 0.052, 0.537, -0.03, -0.526),
        make_part("base_stretcher", 0.032, 0.037, 1.021, 0.537, -0.269, 0.002),
        make_part("leg", 0.032, 1.043, 0.052, 0.537, -0.03, 0.526),
    ]
