from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pedestal: foot disc, column, and the seat as the mounting plate on top.
    base_cf = group_parts(parts_in_shape, [0, 2, 3])
    base = pedestal_base(base_cf, base_style="disc", column_width=0.15, leg_height=0.05, has_mount_plate=True)
    return base + [make_part("back_surface", 0.78, 0.888, 0.156, 0.0, 0.377, -0.336)]
