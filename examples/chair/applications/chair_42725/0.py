from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Swivel chair on a round floor plate: disc base and a central column.
    base = pedestal_base(group_parts(parts_in_shape, [2, 3]), base_style="disc", column_width=0.15, leg_height=0.05, has_mount_plate=False)
    seat_shell = make_part("seat_surface", 0.78, 0.13, 0.675, 0.0, -0.039, 0.084)
    back_shell = make_part("back_surface", 0.78, 0.888, 0.156, 0.0, 0.377, -0.336)
    return base + [seat_shell, back_shell]
