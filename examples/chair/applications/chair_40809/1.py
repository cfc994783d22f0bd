from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Framed panel back; panel runs the full post height.
    legs_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    legs = four_leg_base(legs_cf, leg_width=0.1, leg_depth=0.1, stretcher_style="none")
    back_cf = group_parts(parts_in_shape, [5, 6, 7])
    back = panel_back_with_frame(back_cf, post_width=0.08, panel_height=1.0, panel_depth=0.6)
    return legs + back + [make_part("seat_surface", 0.792, 0.156, 0.869, 0.0, -0.1, 0.0)]
