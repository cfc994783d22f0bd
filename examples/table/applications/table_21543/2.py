from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Three supports of two inset legs on a runner: the library has none, so all parts are explicit.
    return [
        make_part("top_surface", 1.61, 0.042, 1.074, 0.0, 0.232, 0.0),
        make_part("leg", 0.08, 0.409, 0.078, -0.003, 0.006, -0.127),
        make_part("base_runner", 0.065, 0.083, 0.778, 0.0, -0.212, 0.0),
        make_part("leg", 0.08, 0.409, 0.078, -0.003, 0.006, 0.127),
        make_part("leg", 0.049, 0.414, 0.089, -0.788, 0.008, -0.133),
        make_part("base_runner", 0.034, 0.076, 0.778, -0.788, -0.215, 0.0),
        make_part("leg", 0.049, 0.414, 0.089, -0.788, 0.008, 0.133),
        make_part("leg", 0.049, 0.414, 0.089, 0.788, 0.008, -0.133),
        make_part("base_runner", 0.034, 0.076, 0.778, 0.788, -0.215, 0.0),
        make_part("leg", 0.049, 0.414, 0.089, 0.788, 0.008, 0.133),
    ]
