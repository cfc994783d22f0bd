from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs with a low shelf; two side stretchers.
    legs_cf = group_parts(parts_in_shape, [1, 3, 4, 6, 7])
    shelf_legs = shelf_base(legs_cf, leg_width=0.05, leg_depth=0.11, num_shelves=1, shelf_height=0.16, shelf_thickness=0.05)
    others = [
        make_part("top_surface", 1.519, 0.093, 0.813, 0.0, 0.462, 0.0),
        make_part("base_stretcher", 0.039, 0.073, 0.431, -0.55, -0.334, -0.017),
        make_part("base_stretcher", 0.039, 0.073, 0.431, 0.535, -0.334, -0.017),
    ]
    return shelf_legs + others
