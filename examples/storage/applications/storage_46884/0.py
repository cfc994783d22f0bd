from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wide cabinet: shelved box with a back, the two back rails as a stacked pair; outer side panels and door explicit.
    bookcase_cf = group_parts(parts_in_shape, [0, 1, 2, 5, 8, 10])
    bookcase = shelves(bookcase_cf, num_shelves=1, panel_thickness=0.06, shelf_depth=0.98, has_back=True)
    doors_cf = group_parts(parts_in_shape, [3, 4])
    door_parts = doors(doors_cf, num_doors=2, gap=0.05, split="horizontal", has_mullions=False)
    others = [
        make_part("door", 1.428, 0.688, 0.112, 0.0, 0.015, 0.359),
        make_part("frame_panel", 0.119, 0.718, 0.718, -0.777, 0.0, -0.056),
        make_part("frame_panel", 0.119, 0.718, 0.718, 0.777, 0.0, -0.056),
    ]
    return bookcase + door_parts + others
