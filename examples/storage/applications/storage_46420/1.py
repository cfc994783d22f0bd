from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Carcass without back, door pair with the centre stile as mullion; shelf and bars explicit.
    carcass_cf = group_parts(parts_in_shape, [0, 2, 8, 11])
    carcass = box_frame(carcass_cf, panel_thickness=0.03, top_style="inset", has_back=False)
    doors_cf = group_parts(parts_in_shape, [1, 9, 12])
    door_parts = doors(doors_cf, num_doors=2, gap=0.045, split="vertical", has_mullions=True)
    others = [
        make_part("frame_bar", 1.329, 0.127, 0.021, 0.0, -0.443, -0.512),
        make_part("frame_bar", 1.329, 0.127, 0.021, 0.0, 0.443, -0.512),
        make_part("frame_bar", 1.266, 0.063, 0.032, 0.0, 0.475, 0.475),
        make_part("shelf", 1.329, 0.021, 0.95, 0.0, 0.0, -0.021),
        make_part("frame_bar", 0.063, 1.013, 0.032, -0.664, 0.0, 0.475),
        make_part("frame_bar", 0.063, 1.013, 0.032, 0.664, 0.0, 0.475),
    ]
    return carcass + door_parts + others
