from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Open shelving unit plus a centre divider.
    bookcase_cf = group_parts(parts_in_shape, [0, 1, 2, 4, 5, 6, 7])
    bookcase = shelves(bookcase_cf, num_shelves=3, panel_thickness=0.1, shelf_depth=0.9, has_back=False)
    frame_panel = make_part("frame_panel", 0.154, 1.455, 0.368, -0.001, -0.008, 0.0)
    return bookcase + [frame_panel]
