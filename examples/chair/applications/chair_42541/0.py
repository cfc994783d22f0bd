from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four square legs; back panel on two connectors, as boxes.
    legs = four_leg_base(group_parts(parts_in_shape, [1, 2, 3, 4]), leg_width=0.16, leg_depth=0.16, stretcher_style="none")
    seat_board = make_part("seat_surface", 0.877, 0.101, 0.858, -0.001, -0.09, 0.002)
    back = [make_part("back_surface", 0.875, 0.536, 0.076, 0.002, 0.523, -0.388), make_part("back_connector", 0.06, 0.318, 0.092, -0.406, 0.115, -0.385), make_part("back_connector", 0.06, 0.318, 0.092, 0.41, 0.115, -0.385)]
    return legs + [seat_board] + back
