from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two-door cabinet: open box with one shelf, and a door pair; face-frame bars explicit.
    bookcase_cf = group_parts(parts_in_shape, [0, 2, 6, 8, 11])
    bookcase = shelves(bookcase_cf, num_shelves=1, panel_thickness=0.03, shelf_depth=0.96, has_back=False)
    doors_cf = group_parts(parts_in_shape, [9, 12])
    door_parts = doors(doors_cf, num_doors=2, gap=0.02, split="vertical", has_mullions=False)
    others = [
        make_part("frame_bar", 0.127, 0.886, 0.032, 0.0, 0.0, 0.473),
        make_part("frame_bar", 1.329, 0.127, 0.021, 0.0, -0.443, -0.512),
        make_part("frame_bar", 1.329, 0.127, 0.021, 0.0, 0.443, -0.512),
        make_part("frame_bar", 1.266, 0.063, 0.032, 0.0, 0.475, 0.475),
        make_part("frame_bar", 0.063, 1.013, 0.032, -0.664, 0.0, 0.475),
        make_part("frame_bar", 0.063, 1.013, 0.032, 0.664, 0.0, 0.475),
    ]
    return bookcase + door_parts + others
