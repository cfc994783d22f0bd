from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Narrow cupboard on a four-board plinth; carcass, rails and door explicit.
    plinth_cf = group_parts(parts_in_shape, [0, 1, 2, 3])
    plinth_parts = plinth(plinth_cf, panels="front_back", thickness=0.02, front_setback=0.0)
    others = [
        make_part("frame_panel", 0.465, 0.034, 1.052, 0.0, -0.57, -0.052),
        make_part("frame_panel", 0.034, 1.352, 1.052, -0.249, 0.09, -0.052),
        make_part("frame_bar", 0.465, 0.178, 0.023, 0.0, 0.642, -0.566),
        make_part("frame_bar", 0.465, 0.034, 0.178, 0.0, 0.748, -0.489),
        make_part("frame_bar", 0.465, 0.288, 0.032, 0.0, 0.621, 0.458),
        make_part("door", 0.527, 1.339, 0.11, 0.0, 0.095, 0.53),
        make_part("frame_panel", 0.034, 1.352, 1.052, 0.249, 0.09, -0.052),
    ]
    return plinth_parts + others
