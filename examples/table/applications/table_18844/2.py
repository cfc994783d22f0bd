from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs braced by an H stretcher without aprons: not covered by the library, parts given explicitly.
    return [
        make_part("top_surface", 1.519, 0.093, 0.813, 0.0, 0.462, 0.0),
        make_part("base_stretcher", 1.054, 0.053, 0.036, -0.002, -0.34, -0.018),
        make_part("base_stretcher", 0.039, 0.073, 0.431, -0.55, -0.334, -0.017),
        make_part("leg", 0.055, 0.928, 0.056, -0.548, -0.044, -0.257),
        make_part("leg", 0.055, 0.928, 0.056, -0.548, -0.044, 0.217),
        make_part("base_stretcher", 0.039, 0.073, 0.431, 0.535, -0.334, -0.017),
        make_part("leg", 0.055, 0.928, 0.056, 0.533, -0.044, -0.257),
        make_part("leg", 0.055, 0.928, 0.056, 0.533, -0.044, 0.217),
    ]
