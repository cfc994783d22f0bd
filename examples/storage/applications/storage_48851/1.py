from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass with back; shelves explicit.
    carcass_cf = group_parts(parts_in_shape, [0, 1, 2, 3, 5])
    carcass = box_frame(carcass_cf, panel_thickness=0.29, top_style="inset", has_back=True, back_inset=0.15)
    others = [
        make_part("shelf", 1.293, 0.091, 0.201, -0.02, -0.358, 0.092),
        make_part("shelf", 1.293, 0.091, 0.201, -0.02, -0.016, 0.092),
        make_part("shelf", 1.293, 0.091, 0.201, -0.02, 0.328, 0.092),
    ]
    return carcass + others
