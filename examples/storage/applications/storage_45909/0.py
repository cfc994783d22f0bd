from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Low sideboard on a plinth.
    parts = []
    parts += plinth(group_parts(parts_in_shape, [1, 2, 3]), panels="front_back", thickness=0.05, front_setback=0.05)
    parts.append(make_part("frame_panel", 1.708, 0.638, 0.627, 0.005, 0.081, 0.006))
    return parts
