from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cupboard carcass with top and bottom over the sides, face frame, one shelf and a door.
    carcass = box_frame(group_parts(parts_in_shape, [0, 1, 2, 8, 10]), panel_thickness=0.03, top_style="overlay", has_back=True, back_inset=0.15)
    face = face_frame(group_parts(parts_in_shape, [3, 4, 7, 9]), num_rails=0, bar_width=0.07, has_center_stile=False)
    others = [
        make_part("shelf", 0.854, 0.026, 1.165, 0.001, 0.0, -0.027),
        make_part("door", 0.906, 1.216, 0.038, 0.0, 0.013, 0.621),
    ]
    return carcass + face + others
