from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cabinet carcass on a plinth, with a door and a top rail.
    parts = []
    parts += box_frame(group_parts(parts_in_shape, [4, 5, 6, 7, 10]), panel_thickness=0.03, top_style="inset", has_back=True, back_inset=0.0)
    parts += plinth(group_parts(parts_in_shape, [1, 2, 3]), panels="front", thickness=0.02, front_setback=0.0)
    parts.append(make_part("base_panel", 0.862, 0.011, 0.856, -0.008, -0.711, -0.109))
    parts.append(make_part("frame_bar", 0.806, 0.268, 0.03, -0.002, 0.582, 0.427))
    parts.append(make_part("door", 0.863, 1.25, 0.103, -0.002, 0.092, 0.494))
    return parts
