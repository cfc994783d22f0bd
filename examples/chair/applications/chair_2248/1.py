from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Runner base without the seat frame; the seat frame bars are the seat's side rails.
    base_cf = group_parts(parts_in_shape, [4, 5, 6, 7, 8, 9])
    base = sled_base(base_cf, runner_height=0.08, rail_width=0.05, upright_depth=0.08, upright_style="front_back")
    seat_cf = group_parts(parts_in_shape, [1, 2, 3])
    seat_parts = seat(seat_cf, surface_thickness=0.55, support_style="side_rails", rail_width=0.07)
    back = make_part("back_surface", 0.873, 0.969, 0.088, -0.002, 0.3, -0.395)
    return base + seat_parts + [back]
