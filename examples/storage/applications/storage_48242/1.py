from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Block body on a plinth of two side boards and front and back boards.
    plinth_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    plinth_parts = plinth(plinth_cf, panels="front_back", thickness=0.02, front_setback=0.02)
    frame_panel = make_part("frame_panel", 1.292, 1.102, 0.889, 0.0, 0.069, 0.0)
    return plinth_parts + [frame_panel]
