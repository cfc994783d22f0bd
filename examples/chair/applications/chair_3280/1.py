from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Back frame = two posts with a top and a bottom rail (ladder with 2 rungs); slats as boxes.
    legs_cf = group_parts(parts_in_shape, [1, 2, 3, 4])
    legs = four_leg_base(legs_cf, leg_width=0.09, leg_depth=0.11, stretcher_style="none")
    frame_cf = group_parts(parts_in_shape, [5, 6, 7, 12])
    frame = ladder_back(frame_cf, num_rungs=2, post_width=0.09, rung_height=0.13, rung_depth=0.31, bottom_gap=0.0)
    slats = [make_part("back_surface", 0.093, 0.588, 0.061, -0.249, 0.371, -0.363), make_part("back_surface", 0.093, 0.588, 0.061, -0.085, 0.369, -0.363), make_part("back_surface", 0.093, 0.588, 0.061, 0.078, 0.369, -0.363), make_part("back_surface", 0.093, 0.588, 0.061, 0.241, 0.368, -0.363)]
    return legs + frame + slats + [make_part("seat_surface", 0.91, 0.121, 0.787, -0.003, 0.015, 0.06)]
