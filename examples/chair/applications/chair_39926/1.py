from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Sled base (runners + uprights); seat = cushion on two side rails.
    base = sled_base(group_parts(parts_in_shape, [4, 5, 6, 7, 8, 9]), runner_height=0.12, rail_width=0.05, upright_depth=0.06,
                     upright_style="front_back", has_top_rails=False)
    seat_parts = seat(group_parts(parts_in_shape, [1, 2, 3]), surface_thickness=0.77, support_style="side_rails", rail_width=0.05)
    back = make_part("back_surface", 0.873, 0.968, 0.086, -0.003, 0.301, -0.394)
    return base + seat_parts + [back]
