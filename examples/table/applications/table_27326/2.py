from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # H-stretcher base without aprons, which no function covers; explicit parts.
    return [
        make_part("top_surface", 1.608, 0.059, 0.833, 0.0, 0.395, 0.0),
        make_part("base_stretcher", 1.548, 0.029, 0.029, 0.0, -0.29, 0.0),
        make_part("leg", 0.029, 0.789, 0.029, -0.789, -0.03, -0.373),
        make_part("base_stretcher", 0.029, 0.029, 0.714, -0.789, -0.29, 0.0),
        make_part("leg", 0.029, 0.789, 0.029, -0.789, -0.03, 0.373),
        make_part("leg", 0.029, 0.789, 0.029, 0.789, -0.03, -0.373),
        make_part("base_stretcher", 0.029, 0.029, 0.714, 0.789, -0.29, 0.0),
        make_part("leg", 0.029, 0.789, 0.029, 0.789, -0.03, 0.373),
    ]
