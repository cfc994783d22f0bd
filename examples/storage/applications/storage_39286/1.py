from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass and a four-board plinth.
    carcass_cf = group_parts(parts_in_shape, [4, 5, 6, 7, 10])
    carcass = box_frame(carcass_cf, panel_thickness=0.03, top_style="inset", has_back=True, back_inset=0.0)
    plinth_cf = group_parts(parts_in_shape, [0, 1, 2, 3])
    plinth_parts = plinth(plinth_cf, panels="front_back", thickness=0.02, front_setback=0.0)
    others = [
        make_part("frame_bar", 0.806, 0.268, 0.03, -0.002, 0.582, 0.427),
        make_part("door", 0.863, 1.25, 0.103, -0.002, 0.092, 0.494),
    ]
    return carcass + plinth_parts + others
