from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Bookcase: carcass with back and three shelves.
    bookcase_cf = group_parts(parts_in_shape, [0, 1, 2, 3, 4, 5, 6, 7])
    bookcase = shelves(bookcase_cf, num_shelves=3, panel_thickness=0.19, shelf_depth=0.68, has_back=True)
    return bookcase
