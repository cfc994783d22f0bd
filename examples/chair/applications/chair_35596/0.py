from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Club chair: two solid arm blocks, a thick seat cushion, a back cushion, four short feet.
    arms = armrests(group_parts(parts_in_shape, [2, 3]), arm_width=0.12, style="solid")
    feet = four_leg_base(group_parts(parts_in_shape, [4, 5, 6, 7]), leg_width=0.11, leg_depth=0.08, stretcher_style="none")
    seat_cushion = make_part("seat_surface", 0.969, 0.193, 1.107, -0.051, -0.271, 0.001)
    back_cushion = make_part("back_surface", 0.878, 0.946, 0.303, 0.001, 0.085, -0.519)
    return arms + feet + [seat_cushion, back_cushion]
