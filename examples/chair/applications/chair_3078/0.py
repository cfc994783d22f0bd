from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs joined by a side stretcher on each side; the lower front bar is separate.
    base = four_leg_base(group_parts(parts_in_shape, [3, 4, 5, 6, 7, 8]), leg_width=0.11, leg_depth=0.09, stretcher_style="side",
                         stretcher_height=0.56, stretcher_thickness=0.04)
    front_bar = make_part("bar_stretcher", 0.47, 0.038, 0.038, 0.0, -0.396, 0.343)
    seat_block = make_part("seat_surface", 0.628, 0.177, 0.553, 0.0, 0.227, 0.093)
    back = make_part("back_surface", 0.628, 0.733, 0.189, 0.0, 0.508, -0.275)
    return base + [front_bar, seat_block, back]
