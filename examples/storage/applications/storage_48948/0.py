from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Open bookcase without back: sides, top, bottom and three shelves; the middle divider explicit.
    parts = []
    parts += shelves(group_parts(parts_in_shape, [0, 1, 2, 4, 5, 6, 7]), num_shelves=3, panel_thickness=0.35, shelf_depth=0.99, has_back=False)
    parts.append(make_part("frame_panel", 0.154, 1.455, 0.368, -0.001, -0.008, 0.0))
    return parts
