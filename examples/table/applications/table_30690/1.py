from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Coffee table whose base is legs with a shelf between them.
    shelf_legs = shelf_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5]), leg_width=0.1, leg_depth=0.3, num_shelves=1, shelf_height=0.4, shelf_thickness=0.1)
    top = make_part("top_surface", 1.657, 0.286, 0.878, 0.0, 0.095, 0.0)
    return shelf_legs + [top]
