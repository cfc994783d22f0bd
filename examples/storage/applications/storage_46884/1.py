from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass with an inset back; the back rails as a two-row stack; the rest explicit.
    carcass_cf = group_parts(parts_in_shape, [0, 1, 2, 8, 10])
    carcass = box_frame(carcass_cf, panel_thickness=0.06, top_style="inset", has_back=True, back_inset=0.04)
    drawers_cf = group_parts(parts_in_shape, [3, 4])
    drawer_parts = drawer_stack(drawers_cf, num_drawers=2, num_columns=1, gap=0.06, has_dividers=False)
    others = [
        make_part("shelf", 1.344, 0.045, 0.658, 0.0, 0.059, -0.026),
        make_part("door", 1.428, 0.688, 0.112, 0.0, 0.015, 0.359),
        make_part("frame_panel", 0.119, 0.718, 0.718, -0.777, 0.0, -0.056),
        make_part("frame_panel", 0.119, 0.718, 0.718, 0.777, 0.0, -0.056),
    ]
    return carcass + drawer_parts + others
