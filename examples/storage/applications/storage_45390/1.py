from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass with a back panel; the rest explicit.
    carcass = box_frame(group_parts(parts_in_shape, [3, 4, 5, 6, 9]), panel_thickness=0.05, top_style="inset", has_back=True, back_inset=0.0)
    others = [
        make_part("base_panel", 0.833, 0.17, 0.861, -0.025, -0.627, -0.112),
        make_part("base_panel", 0.835, 0.169, 0.027, -0.024, -0.627, 0.312),
        make_part("base_panel", 0.053, 0.171, 0.861, 0.416, -0.628, -0.112),
        make_part("frame_bar", 0.804, 0.268, 0.03, -0.011, 0.58, 0.424),
        make_part("door", 0.861, 1.248, 0.103, -0.011, 0.09, 0.491),
    ]
    return carcass + others
