from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Face frame with centre stile, carcass with back, and two doors.
    parts = []
    parts += face_frame(group_parts(parts_in_shape, [1, 5, 7, 10]), num_rails=0, bar_width=0.06, has_center_stile=True)
    parts += box_frame(group_parts(parts_in_shape, [0, 2, 3, 4, 8, 11]), panel_thickness=0.03, top_style="inset", has_back=True, back_inset=0.0)
    parts += doors(group_parts(parts_in_shape, [9, 12]), num_doors=2, gap=0.02, split="vertical", has_mullions=False)
    parts.append(make_part("shelf", 1.329, 0.021, 0.95, 0.0, 0.0, -0.021))
    return parts
