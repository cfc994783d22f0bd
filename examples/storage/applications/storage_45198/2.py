from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Face frame with a middle rail; four-board plinth.
    face_cf = group_parts(parts_in_shape, [4, 8, 10, 13])
    face = face_frame(face_cf, num_rails=1, bar_width=0.06, has_center_stile=False)
    plinth_cf = group_parts(parts_in_shape, [0, 1, 2])
    plinth_parts = plinth(plinth_cf, panels="front_back", thickness=0.03, front_setback=0.05)
    others = [
        make_part("frame_panel", 0.846, 1.253, 0.046, -0.001, 0.093, -0.507),
        make_part("frame_bar", 0.814, 0.125, 0.032, 0.0, 0.658, -0.514),
        make_part("shelf", 0.814, 0.032, 0.925, 0.0, -0.11, -0.021),
        make_part("door", 0.862, 1.238, 0.072, 0.0, 0.1, 0.509),
        make_part("shelf", 0.814, 0.032, 0.925, 0.0, 0.296, -0.021),
        make_part("frame_panel", 0.02, 1.253, 0.971, -0.418, 0.093, -0.044),
        make_part("frame_bar", 0.125, 0.02, 0.939, -0.344, 0.678, -0.028),
        make_part("frame_panel", 0.02, 1.253, 0.971, 0.418, 0.093, -0.044),
        make_part("frame_bar", 0.125, 0.02, 0.939, 0.344, 0.678, -0.028),
    ]
    return face + plinth_parts + others
