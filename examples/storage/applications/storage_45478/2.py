from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Plinth under the body.
    parts = []
    parts += plinth(group_parts(parts_in_shape, [1, 2, 3]), panels="back", thickness=0.12)
    parts.append(make_part("frame_panel", 1.393, 0.994, 0.866, 0.0, 0.075, 0.0))
    return parts
