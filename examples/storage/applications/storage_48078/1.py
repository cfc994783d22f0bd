from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass with back panel from the library; the five shelves explicit (not evenly spaced).
    carcass_cf = group_parts(parts_in_shape, [0, 1, 2, 3, 5])
    carcass = box_frame(carcass_cf, panel_thickness=0.09, top_style="inset", has_back=True, back_inset=0.06)
    others = [
        make_part("shelf", 0.367, 0.063, 0.285, -0.006, -0.595, 0.038),
        make_part("shelf", 0.367, 0.063, 0.285, -0.006, -0.264, 0.038),
        make_part("shelf", 0.367, 0.063, 0.285, -0.006, 0.067, 0.038),
        make_part("shelf", 0.367, 0.063, 0.285, -0.006, 0.399, 0.038),
        make_part("shelf", 0.367, 0.063, 0.285, -0.006, 0.73, 0.038),
    ]
    return carcass + others
