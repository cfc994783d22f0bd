from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Drawer front and door as two stacked doors, face frame and plinth.
    door_parts = doors(group_parts(parts_in_shape, [8, 9]), num_doors=2, gap=0.02, split="horizontal", has_mullions=False)
    face = face_frame(group_parts(parts_in_shape, [4, 7, 10, 13]), num_rails=0, bar_width=0.06, has_center_stile=False)
    plinth_parts = plinth(group_parts(parts_in_shape, [0, 1, 2]), panels="back", thickness=0.04)
    others = [
        make_part("frame_panel", 0.793, 1.379, 0.052, 0.002, 0.103, -0.431),
        make_part("frame_bar", 0.758, 0.138, 0.035, 0.0, 0.724, -0.441),
        make_part("frame_bar", 0.69, 0.068, 0.035, 0.0, 0.459, 0.352),
        make_part("frame_panel", 0.022, 1.379, 0.793, -0.392, 0.103, -0.062),
        make_part("frame_bar", 0.138, 0.022, 0.758, -0.311, 0.746, -0.044),
        make_part("frame_panel", 0.022, 1.379, 0.793, 0.392, 0.103, -0.062),
        make_part("frame_bar", 0.138, 0.022, 0.758, 0.311, 0.746, -0.044),
    ]
    return door_parts + face + plinth_parts + others
