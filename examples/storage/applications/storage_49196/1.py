from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Open carcass (sides, top, bottom); back and the unevenly spaced shelves explicit.
    carcass_cf = group_parts(parts_in_shape, [0, 1, 2, 5])
    carcass = box_frame(carcass_cf, panel_thickness=0.18, top_style="inset", has_back=False)
    others = [
        make_part("frame_panel", 1.335, 1.328, 0.192, 0.004, 0.008, -0.214),
        make_part("shelf", 1.151, 0.125, 0.428, -0.003, -0.12, 0.095),
        make_part("shelf", 1.151, 0.125, 0.428, -0.003, 0.333, 0.095),
    ]
    return carcass + others
