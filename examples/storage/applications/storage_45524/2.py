from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass of back, sides and shelves, face frame and plinth.
    carcass = box_frame(group_parts(parts_in_shape, [3, 5, 8, 10, 13]), panel_thickness=0.05, top_style="inset", has_back=True, back_inset=0.0)
    face = face_frame(group_parts(parts_in_shape, [4, 7, 9, 12]), num_rails=0, bar_width=0.06, has_center_stile=False)
    plinth_parts = plinth(group_parts(parts_in_shape, [0, 1, 2]), panels="back", thickness=0.03)
    others = [
        make_part("door", 0.86, 1.236, 0.089, 0.0, 0.102, 0.5),
        make_part("frame_bar", 0.125, 0.022, 0.929, -0.344, 0.677, -0.041),
        make_part("frame_bar", 0.125, 0.022, 0.929, 0.344, 0.677, -0.041),
    ]
    return carcass + face + plinth_parts + others
