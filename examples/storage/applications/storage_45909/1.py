from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Sideboard block on a plinth of side boards and a back board.
    plinth_cf = group_parts(parts_in_shape, [1, 2, 3])
    plinth_parts = plinth(plinth_cf, panels="back", thickness=0.04)
    frame_panel = make_part("frame_panel", 1.708, 0.638, 0.627, 0.005, 0.081, 0.006)
    return plinth_parts + [frame_panel]
