from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wide cabinet block on a plinth open at the front.
    plinth_parts = plinth(group_parts(parts_in_shape, [1, 2, 3]), panels="back", thickness=0.01)
    frame_panel = make_part("frame_panel", 1.393, 0.994, 0.866, 0.0, 0.075, 0.0)
    return plinth_parts + [frame_panel]
