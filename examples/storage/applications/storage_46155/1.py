from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Open-back carcass on a plinth.
    carcass = box_frame(group_parts(parts_in_shape, [4, 5, 7, 10]), panel_thickness=0.05, top_style="inset", has_back=False)
    plinth_parts = plinth(group_parts(parts_in_shape, [0, 1, 2, 3]), panels="front_back", thickness=0.02, front_setback=0.0)
    others = [
        make_part("frame_bar", 0.465, 0.178, 0.023, 0.0, 0.642, -0.566),
        make_part("frame_bar", 0.465, 0.288, 0.032, 0.0, 0.621, 0.458),
        make_part("door", 0.527, 1.339, 0.11, 0.0, 0.095, 0.53),
    ]
    return carcass + plinth_parts + others
