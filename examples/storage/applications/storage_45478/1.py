from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Box carcass: body and base boards.
    parts = []
    parts += box_frame(group_parts(parts_in_shape, [0, 1, 2, 3]), panel_thickness=0.1, top_style="inset", has_back=False)
    return parts
