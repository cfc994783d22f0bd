from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Solid arms; everything else kept as boxes.
    arm_cf = group_parts(parts_in_shape, [2, 3])
    arms = armrests(arm_cf, arm_width=0.15, style="solid")
    return arms + [make_part("seat_surface", 0.969, 0.193, 1.107, -0.051, -0.271, 0.001), make_part("back_surface", 0.878, 0.946, 0.303, 0.001, 0.085, -0.519), make_part("foot", 0.129, 0.091, 0.086, -0.508, -0.512, -0.492), make_part("foot", 0.129, 0.091, 0.086, 0.502, -0.507, -0.491), make_part("foot", 0.129, 0.091, 0.086, -0.508, -0.512, 0.495), make_part("foot", 0.129, 0.091, 0.086, 0.502, -0.507, 0.492)]
