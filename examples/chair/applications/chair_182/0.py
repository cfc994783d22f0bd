from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Solid back slab, a seat support block and four legs; the legs are deep side boards
    # (they run almost half the seat depth), so leg_depth is large.
    legs = four_leg_base(group_parts(parts_in_shape, [2, 3, 4, 5]), leg_width=0.13, leg_depth=0.42, stretcher_style="none")
    back = make_part("back_surface", 0.677, 0.87, 0.111, -0.002, 0.345, -0.47)
    seat_block = make_part("seat_support", 0.677, 0.184, 0.683, 0.002, -0.167, -0.178)
    return legs + [back, seat_block]
