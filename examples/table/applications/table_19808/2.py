from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # The frame under the top is an apron box (side aprons, back apron, one wide front board).
    parts = []
    parts += drawer_apron(group_parts(parts_in_shape, [3, 4, 5, 6]), num_drawers=1, apron_thickness=0.02, drawer_gap=0.0, has_back_apron=True)
    parts.append(make_part("base_stretcher", 1.588, 0.028, 0.028, 0.0, -0.3, -0.19))
    parts.append(make_part("base_stretcher", 1.588, 0.028, 0.028, 0.0, -0.3, 0.19))
    parts.append(make_part("top_surface", 1.643, 0.028, 0.41, 0.002, 0.509, 0.002))
    parts.append(make_part("leg", 0.036, 1.044, 0.036, -0.808, 0.0, -0.192))
    parts.append(make_part("base_stretcher", 0.028, 0.028, 0.349, -0.808, -0.3, 0.002))
    parts.append(make_part("leg", 0.036, 1.044, 0.036, -0.808, 0.0, 0.192))
    parts.append(make_part("leg", 0.036, 1.044, 0.036, 0.808, 0.0, -0.192))
    parts.append(make_part("base_stretcher", 0.028, 0.028, 0.349, 0.808, -0.3, 0.002))
    parts.append(make_part("leg", 0.036, 1.044, 0.036, 0.808, 0.0, 0.192))
    return parts
