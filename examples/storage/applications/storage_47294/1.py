from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Box with back and one shelf, face frame on the front, door explicit.
    bookcase = shelves(group_parts(parts_in_shape, [0, 1, 2, 5, 8, 10]), num_shelves=1, panel_thickness=0.03, shelf_depth=0.99, has_back=True)
    face = face_frame(group_parts(parts_in_shape, [3, 4, 7, 9]), num_rails=0, bar_width=0.07, has_center_stile=False)
    door = make_part("door", 0.906, 1.216, 0.038, 0.0, 0.013, 0.621)
    return bookcase + face + [door]
