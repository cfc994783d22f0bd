from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cabinet on a plinth with a recessed kick board.
    parts = []
    parts += plinth(group_parts(parts_in_shape, [1, 2, 3, 4]), panels="front", thickness=0.02, front_setback=0.01)
    parts.append(make_part("frame_panel", 0.976, 1.221, 1.037, 0.0, 0.092, 0.0))
    return parts
