from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Legs with side stretchers; the front and back cross bars sit lower, kept as boxes.
    base_cf = group_parts(parts_in_shape, [8, 9, 10, 11, 12, 13])
    base = four_leg_base(base_cf, leg_width=0.08, leg_depth=0.13, stretcher_style="side",
                         stretcher_height=0.29, stretcher_thickness=0.06)
    back_cf = group_parts(parts_in_shape, [3, 4, 5, 6, 7])
    back = ladder_back(back_cf, num_rungs=3, post_width=0.08, rung_height=0.1, rung_depth=0.3, bottom_gap=0.2)
    bars = [make_part("bar_stretcher", 0.552, 0.049, 0.033, 0.004, -0.714, -0.279), make_part("bar_stretcher", 0.552, 0.049, 0.033, 0.004, -0.714, 0.336)]
    return base + bars + back + [make_part("seat_surface", 0.662, 0.117, 0.66, 0.001, -0.162, 0.026)]
