from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Tall block on an open-front plinth (sides and back board).
    plinth_cf = group_parts(parts_in_shape, [1, 2, 3])
    plinth_parts = plinth(plinth_cf, panels="back", thickness=0.03)
    frame_panel = make_part("frame_panel", 0.791, 1.033, 1.138, 0.0, 0.197, 0.009)
    return plinth_parts + [frame_panel]
