from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Face frame with one rail under the drawer, a drawer-and-door stack, and a plinth.
    face = face_frame(group_parts(parts_in_shape, [4, 6, 7, 10, 13]), num_rails=1, bar_width=0.06, has_center_stile=False)
    plinth_parts = plinth(group_parts(parts_in_shape, [0, 1, 2]), panels="back", thickness=0.04)
    drawer_parts = drawer_stack(group_parts(parts_in_shape, [8, 9]), num_drawers=2, num_columns=1, gap=0.02, has_dividers=False)
    others = [
        make_part("frame_panel", 0.794, 1.38, 0.051, -0.002, 0.103, -0.429),
        make_part("frame_bar", 0.759, 0.138, 0.035, 0.0, 0.726, -0.437),
        make_part("frame_panel", 0.024, 1.38, 0.794, -0.391, 0.103, -0.058),
        make_part("frame_bar", 0.138, 0.024, 0.759, -0.311, 0.748, -0.04),
        make_part("frame_panel", 0.024, 1.38, 0.794, 0.391, 0.103, -0.058),
        make_part("frame_bar", 0.138, 0.024, 0.759, 0.311, 0.748, -0.04),
    ]
    return face + plinth_parts + drawer_parts + others
