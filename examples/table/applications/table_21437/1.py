from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs carrying the top as a shelf.
    parts = []
    parts += shelf_base(group_parts(parts_in_shape, [0, 1, 2, 3, 4]), leg_width=0.09, leg_depth=0.11, num_shelves=1, shelf_height=0.4, shelf_thickness=0.1)
    return parts
