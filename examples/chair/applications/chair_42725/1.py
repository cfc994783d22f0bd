from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Office chair: five-star base, gas lift and mounting plate.
    base = pedestal_base(group_parts(parts_in_shape, [2, 3]), base_style="star", num_legs=5, column_width=0.15, leg_height=0.05,
                         has_mount_plate=True)
    return base + [make_part("seat_surface", 0.78, 0.13, 0.675, 0.0, -0.039, 0.084), make_part("back_surface", 0.78, 0.888, 0.156, 0.0, 0.377, -0.336)]
