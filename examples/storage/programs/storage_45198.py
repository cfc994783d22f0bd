from library import *


def program() -> List[Part]:
    # storage_45198: Cupboard on an open-front plinth: face frame round the door, sides, back, two shelves and top bars.
    # frames in the normalised coordinates of shapes/storage_45198.json
    face_cf = CoordFrame(0.8774, 1.2535, 0.0317, 0.0, 0.0933, 0.4564)
    face = face_frame(face_cf, num_rails=0, bar_width=0.06, has_center_stile=False)
    plinth_parts_cf = CoordFrame(0.8558, 0.2471, 0.8875, 0.0, -0.5972, -0.1012)
    plinth_parts = plinth(plinth_parts_cf, panels="back", thickness=0.03)
    others = [
        make_part("frame_panel", 0.846, 1.253, 0.046, -0.001, 0.093, -0.507),
        make_part("frame_panel", 0.02, 1.253, 0.971, -0.418, 0.093, -0.044),
        make_part("frame_panel", 0.02, 1.253, 0.971, 0.418, 0.093, -0.044),
        make_part("shelf", 0.814, 0.032, 0.925, 0.0, -0.11, -0.021),
        make_part("shelf", 0.814, 0.032, 0.925, 0.0, 0.296, -0.021),
        make_part("frame_bar", 0.814, 0.125, 0.032, 0.0, 0.658, -0.514),
        make_part("frame_bar", 0.125, 0.02, 0.939, -0.344, 0.678, -0.028),
        make_part("frame_bar", 0.125, 0.02, 0.939, 0.344, 0.678, -0.028),
        make_part("door", 0.862, 1.238, 0.072, 0.0, 0.1, 0.509),
    ]
    return face + plinth_parts + others
