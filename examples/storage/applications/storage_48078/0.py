from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Tall narrow bookcase with five shelves and a back.
    bookcase_cf = group_parts(parts_in_shape, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9])
    bookcase = shelves(bookcase_cf, num_shelves=5, panel_thickness=0.17, shelf_depth=0.94, has_back=True)
    return bookcase
