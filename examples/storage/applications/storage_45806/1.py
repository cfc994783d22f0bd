from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass with back; shelves explicit.
    parts = []
    parts += box_frame(group_parts(parts_in_shape, [0, 1, 2, 3, 5]), panel_thickness=0.16, top_style="inset", has_back=True, back_inset=0.19)
    parts.append(make_part("shelf", 0.984, 0.11, 0.257, 0.0, -0.347, 0.153))
    parts.append(make_part("shelf", 0.984, 0.11, 0.257, 0.0, 0.033, 0.153))
    parts.append(make_part("shelf", 0.984, 0.11, 0.257, 0.0, 0.413, 0.153))
    return parts
