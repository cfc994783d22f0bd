from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Open bookcase: box with back and three shelves.
    bookcase = shelves(group_parts(parts_in_shape, [0, 1, 2, 3, 4, 5, 6, 7]), num_shelves=3, panel_thickness=0.28, shelf_depth=0.95, has_back=True)
    return bookcase
