from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # A lower shelf between the legs, and an apron box under the top.
    shelf_legs = shelf_base(group_parts(parts_in_shape, [1, 4, 7, 8, 11]), leg_width=0.06, leg_depth=0.09, num_shelves=1, shelf_height=0.21, shelf_thickness=0.03)
    apron_box = drawer_apron(group_parts(parts_in_shape, [2, 3, 6, 10]), num_drawers=1, apron_thickness=0.06, drawer_gap=0.0, has_back_apron=True)
    others = [
        make_part("top_surface", 1.362, 0.029, 1.05, 0.0, 0.496, 0.0),
        make_part("base_stretcher", 0.078, 0.03, 0.681, -0.587, -0.285, -0.057),
        make_part("base_stretcher", 0.078, 0.03, 0.681, 0.587, -0.285, -0.057),
    ]
    return shelf_legs + apron_box + others
