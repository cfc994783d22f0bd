from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Kitchen mixer with a right-hand lever.
    deck_cf = group_parts(parts_in_shape, [0, 1])
    deck = base_plate(deck_cf)
    spout_cf = group_parts(parts_in_shape, [2, 3, 4])
    spout_parts = spout(spout_cf, tube_depth=0.2, run_height=0.12, outlet_height=0.45, has_outlet=True)
    lever_cf = group_parts(parts_in_shape, [5, 6])
    lever = single_lever(lever_cf, lever_length=0.65, lever_height=0.3, lever_width=0.45, direction="right")
    return deck + spout_parts + lever
