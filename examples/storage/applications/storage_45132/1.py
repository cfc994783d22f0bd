from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cabinet body on a plinth.
    plinth_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    plinth_parts = plinth(plinth_cf, panels="front_back", thickness=0.08, front_setback=0.08)
    frame_panel = make_part("frame_panel", 0.976, 1.221, 1.037, 0.0, 0.092, 0.0)
    return plinth_parts + [frame_panel]
