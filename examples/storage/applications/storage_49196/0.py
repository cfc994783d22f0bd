from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Low bookcase: box with back and two shelves.
    bookcase = shelves(group_parts(parts_in_shape, [0, 1, 2, 3, 4, 5, 6]), num_shelves=2, panel_thickness=0.16, shelf_depth=0.85, has_back=True)
    return bookcase
