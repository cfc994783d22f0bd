from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four legs tied by low side stretchers (the bars along the floor).
    legs_cf = group_parts(parts_in_shape, [4, 5, 6, 7, 8, 9])
    legs = four_leg_base(legs_cf, leg_width=0.1, leg_depth=0.06, stretcher_style="side",
                         stretcher_height=0.1, stretcher_thickness=0.1)
    rails = [make_part("seat_frame", 0.061, 0.03, 0.786, -0.405, -0.271, 0.044), make_part("seat_frame", 0.044, 0.019, 0.782, 0.417, -0.263, 0.046)]
    return legs + rails + [make_part("seat_surface", 0.873, 0.1, 0.855, 0.002, -0.205, 0.009), make_part("back_surface", 0.873, 0.968, 0.086, -0.003, 0.301, -0.394)]
