from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cabinet with a drawer over a door: face frame and plinth from the library, the rest explicit.
    parts = []
    parts += face_frame(group_parts(parts_in_shape, [4, 7, 10, 13]), num_rails=0, bar_width=0.06, has_center_stile=False)
    parts += plinth(group_parts(parts_in_shape, [0, 1, 2]), panels="back", thickness=0.04)
    parts.append(make_part("frame_panel", 0.794, 1.38, 0.051, -0.002, 0.103, -0.429))
    parts.append(make_part("frame_bar", 0.759, 0.138, 0.035, 0.0, 0.726, -0.437))
    parts.append(make_part("frame_bar", 0.691, 0.068, 0.035, 0.0, 0.461, 0.357))
    parts.append(make_part("drawer_box", 0.812, 0.316, 0.035, 0.0, 0.627, 0.39))
    parts.append(make_part("door", 0.812, 1.031, 0.081, 0.0, -0.064, 0.414))
    parts.append(make_part("frame_panel", 0.024, 1.38, 0.794, -0.391, 0.103, -0.058))
    parts.append(make_part("frame_bar", 0.138, 0.024, 0.759, -0.311, 0.748, -0.04))
    parts.append(make_part("frame_panel", 0.024, 1.38, 0.794, 0.391, 0.103, -0.058))
    parts.append(make_part("frame_bar", 0.138, 0.024, 0.759, 0.311, 0.748, -0.04))
    return parts
