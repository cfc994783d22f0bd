from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cupboard with a face frame on the front and a plinth.
    face_cf = group_parts(parts_in_shape, [4, 7, 9, 12])
    face = face_frame(face_cf, num_rails=0, bar_width=0.12, has_center_stile=False)
    plinth_cf = group_parts(parts_in_shape, [0, 1, 2])
    plinth_parts = plinth(plinth_cf, panels="back", thickness=0.15)
    others = [
        make_part("frame_panel", 0.813, 1.22, 0.047, 0.0, 0.109, -0.521),
        make_part("shelf", 0.813, 0.03, 0.923, 0.0, -0.109, -0.038),
        make_part("door", 0.86, 1.236, 0.089, 0.0, 0.102, 0.5),
        make_part("shelf", 0.813, 0.03, 0.923, 0.0, 0.296, -0.038),
        make_part("frame_panel", 0.022, 1.25, 0.969, -0.417, 0.093, -0.059),
        make_part("frame_bar", 0.125, 0.022, 0.929, -0.344, 0.677, -0.041),
        make_part("frame_panel", 0.022, 1.25, 0.969, 0.417, 0.093, -0.059),
        make_part("frame_bar", 0.125, 0.022, 0.929, 0.344, 0.677, -0.041),
    ]
    return face + plinth_parts + others
