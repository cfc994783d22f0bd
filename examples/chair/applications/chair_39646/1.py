from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Swivel base plus arm rests on one front support each.
    base = pedestal_base(group_parts(parts_in_shape, [1, 2]), base_style="disc", column_width=0.25, leg_height=0.1, has_mount_plate=False)
    arms = armrests(group_parts(parts_in_shape, [5, 6, 7, 8]), arm_width=0.12, style="post", rest_height=0.29, support_depth=0.15)
    return base + arms + [make_part("seat_surface", 0.92, 0.14, 0.919, 0.0, -0.148, 0.005), make_part("back_surface", 0.848, 0.727, 0.09, 0.003, 0.421, -0.404), make_part("back_connector", 0.113, 0.215, 0.102, 0.006, 0.028, -0.414)]
