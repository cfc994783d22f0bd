from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass without a back, on a plinth.
    carcass_cf = group_parts(parts_in_shape, [3, 4, 6, 9])
    carcass = box_frame(carcass_cf, panel_thickness=0.05, top_style="inset", has_back=False)
    plinth_cf = group_parts(parts_in_shape, [0, 1, 2])
    plinth_parts = plinth(plinth_cf, panels="front", thickness=0.15, front_setback=0.0)
    others = [
        make_part("frame_bar", 0.804, 0.166, 0.021, -0.011, 0.6, -0.529),
        make_part("frame_bar", 0.804, 0.268, 0.03, -0.011, 0.58, 0.424),
        make_part("door", 0.861, 1.248, 0.103, -0.011, 0.09, 0.491),
    ]
    return carcass + plinth_parts + others
