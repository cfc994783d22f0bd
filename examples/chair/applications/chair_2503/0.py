from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four square legs; the spindle back (crest rail + five spindles) is kept as boxes.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.08, leg_depth=0.1, stretcher_style="none")
    seat_board = make_part("seat_surface", 0.887, 0.099, 0.852, 0.002, -0.199, 0.0)
    crest = make_part("back_surface", 1.046, 0.19, 0.195, 0.0, 0.665, -0.288)
    spindles = [make_part("back_surface", 0.076, 0.727, 0.076, -0.37, 0.209, -0.289), make_part("back_surface", 0.076, 0.727, 0.076, -0.183, 0.209, -0.289), make_part("back_surface", 0.076, 0.727, 0.076, 0.005, 0.209, -0.289), make_part("back_surface", 0.076, 0.727, 0.076, 0.192, 0.209, -0.289), make_part("back_surface", 0.076, 0.727, 0.076, 0.379, 0.209, -0.289)]
    return legs + [seat_board, crest] + spindles
