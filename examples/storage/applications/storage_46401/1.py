from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Face frame and plinth from the library; drawer, door and panels explicit.
    parts = []
    parts += face_frame(group_parts(parts_in_shape, [4, 7, 10, 13]), num_rails=0, bar_width=0.06, has_center_stile=False)
    parts += plinth(group_parts(parts_in_shape, [0, 1, 2]), panels="back", thickness=0.04)
    parts.append(make_part("frame_panel", 0.793, 1.379, 0.052, 0.002, 0.103, -0.431))
    parts.append(make_part("frame_bar", 0.758, 0.138, 0.035, 0.0, 0.724, -0.441))
    parts.append(make_part("frame_bar", 0.69, 0.068, 0.035, 0.0, 0.459, 0.352))
    parts.append(make_part("drawer_box", 0.81, 0.315, 0.035, 0.0, 0.626, 0.387))
    parts.append(make_part("door", 0.81, 1.027, 0.089, 0.0, -0.064, 0.414))
    parts.append(make_part("frame_panel", 0.022, 1.379, 0.793, -0.392, 0.103, -0.062))
    parts.append(make_part("frame_bar", 0.138, 0.022, 0.758, -0.311, 0.746, -0.044))
    parts.append(make_part("frame_panel", 0.022, 1.379, 0.793, 0.392, 0.103, -0.062))
    parts.append(make_part("frame_bar", 0.138, 0.022, 0.758, 0.311, 0.746, -0.044))
    return parts
