from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Bookcase-like interior behind a face frame, on a plinth.
    parts = []
    parts += shelves(group_parts(parts_in_shape, [3, 5, 6, 9, 11, 12, 14, 15]), num_shelves=2, panel_thickness=0.04, shelf_depth=0.95, has_back=True)
    parts += face_frame(group_parts(parts_in_shape, [4, 8, 10, 13]), num_rails=0, bar_width=0.06, has_center_stile=False)
    parts += plinth(group_parts(parts_in_shape, [0, 1, 2]), panels="back", thickness=0.03)
    parts.append(make_part("door", 0.862, 1.238, 0.072, 0.0, 0.1, 0.509))
    return parts
