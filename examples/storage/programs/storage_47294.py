from library import *


def program() -> List[Part]:
    # storage_47294: Single-door cupboard: box with back and one shelf, a face frame on the front and the door.
    # frames in the normalised coordinates of shapes/storage_47294.json
    bookcase_cf = CoordFrame(0.9035, 1.2414, 1.203, 0.0, 0.0, -0.0384)
    bookcase = shelves(bookcase_cf, num_shelves=1, panel_thickness=0.03, shelf_depth=0.99, has_back=True)
    face_cf = CoordFrame(0.9304, 1.2427, 0.0384, 0.0, 0.0, 0.5823)
    face = face_frame(face_cf, num_rails=0, bar_width=0.07, has_center_stile=False)
    door = make_part("door", 0.906, 1.216, 0.038, 0.0, 0.013, 0.621)
    return bookcase + face + [door]
