from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Plinth of four boards under the body.
    plinth_parts = plinth(group_parts(parts_in_shape, [1, 2, 3]), panels="front_back", thickness=0.03, front_setback=0.05)
    frame_panel = make_part("frame_panel", 0.791, 1.033, 1.138, 0.0, 0.197, 0.009)
    return plinth_parts + [frame_panel]
