from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Bookcase box between the outer side panels.
    bookcase = shelves(group_parts(parts_in_shape, [0, 1, 2, 5, 7, 9]), num_shelves=1, panel_thickness=0.1, shelf_depth=0.9, has_back=True)
    others = [
        make_part("frame_bar", 1.344, 0.239, 0.045, 0.0, -0.194, -0.392),
        make_part("frame_bar", 1.344, 0.239, 0.045, 0.0, 0.194, -0.392),
        make_part("door", 1.428, 0.688, 0.112, 0.0, 0.015, 0.359),
        make_part("frame_panel", 0.044, 0.718, 0.718, -0.695, 0.0, -0.056),
        make_part("frame_panel", 0.044, 0.718, 0.718, 0.695, 0.0, -0.056),
    ]
    return bookcase + others
