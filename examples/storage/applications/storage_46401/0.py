from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cabinet with face frame on a plinth.
    face_cf = group_parts(parts_in_shape, [4, 7, 10, 13])
    face = face_frame(face_cf, num_rails=0, bar_width=0.1, has_center_stile=False)
    plinth_cf = group_parts(parts_in_shape, [0, 1, 2])
    plinth_parts = plinth(plinth_cf, panels="front_back", thickness=0.04, front_setback=0.05)
    others = [
        make_part("frame_panel", 0.793, 1.379, 0.052, 0.002, 0.103, -0.431),
        make_part("frame_bar", 0.758, 0.138, 0.035, 0.0, 0.724, -0.441),
        make_part("frame_bar", 0.69, 0.068, 0.035, 0.0, 0.459, 0.352),
        make_part("drawer_box", 0.81, 0.315, 0.035, 0.0, 0.626, 0.387),
        make_part("door", 0.81, 1.027, 0.089, 0.0, -0.064, 0.414),
        make_part("frame_panel", 0.022, 1.379, 0.793, -0.392, 0.103, -0.062),
        make_part("frame_bar", 0.138, 0.022, 0.758, -0.311, 0.746, -0.044),
        make_part("frame_panel", 0.022, 1.379, 0.793, 0.392, 0.103, -0.062),
        make_part("frame_bar", 0.138, 0.022, 0.758, 0.311, 0.746, -0.044),
    ]
    return face + plinth_parts + others
