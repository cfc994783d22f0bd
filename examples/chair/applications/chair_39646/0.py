from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Office chair: disc foot and a gas-lift column; seat, back, back connector and arms as boxes.
    base = pedestal_base(group_parts(parts_in_shape, [1, 2]), base_style="disc", column_width=0.25, leg_height=0.1, has_mount_plate=False)
    parts = [make_part("seat_surface", 0.92, 0.14, 0.919, 0.0, -0.148, 0.005), make_part("back_surface", 0.848, 0.727, 0.09, 0.003, 0.421, -0.404), make_part("back_connector", 0.113, 0.215, 0.102, 0.006, 0.028, -0.414)]
    arms = [make_part("arm", 0.115, 0.086, 0.787, -0.412, 0.151, -0.067), make_part("arm", 0.097, 0.181, 0.112, -0.407, 0.019, 0.048), make_part("arm", 0.099, 0.068, 0.782, 0.419, 0.149, -0.068), make_part("arm", 0.091, 0.204, 0.086, 0.423, 0.014, 0.038)]
    return base + parts + arms
