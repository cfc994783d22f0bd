from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Bookcase with four shelves.
    bookcase = shelves(group_parts(parts_in_shape, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]), num_shelves=4, panel_thickness=0.17, shelf_depth=0.94, has_back=True)
    return bookcase
