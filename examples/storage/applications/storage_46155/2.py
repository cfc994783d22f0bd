from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cupboard on a recessed plinth.
    parts = []
    parts += plinth(group_parts(parts_in_shape, [0, 1, 2, 3]), panels="front_back", thickness=0.05, front_setback=0.1)
    parts.append(make_part("frame_panel", 0.465, 0.034, 1.052, 0.0, -0.57, -0.052))
    parts.append(make_part("frame_panel", 0.034, 1.352, 1.052, -0.249, 0.09, -0.052))
    parts.append(make_part("frame_bar", 0.465, 0.178, 0.023, 0.0, 0.642, -0.566))
    parts.append(make_part("frame_bar", 0.465, 0.034, 0.178, 0.0, 0.748, -0.489))
    parts.append(make_part("frame_bar", 0.465, 0.288, 0.032, 0.0, 0.621, 0.458))
    parts.append(make_part("door", 0.527, 1.339, 0.11, 0.0, 0.095, 0.53))
    parts.append(make_part("frame_panel", 0.034, 1.352, 1.052, 0.249, 0.09, -0.052))
    return parts
