from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two cross handles and a waterfall spout (no outlet) on a three-collar deck.
    deck_cf = group_parts(parts_in_shape, [0, 1, 2, 3])
    deck = base_plate(deck_cf, num_mounts=3, plate_height=0.5, mount_width=0.4, mount_depth=0.5)
    handles_cf = group_parts(parts_in_shape, [4, 5, 6, 7])
    handles = handle_pair(handles_cf, handle_width=0.24, handle_style="cross", stem_height=0.5)
    spout_cf = group_parts(parts_in_shape, [8, 9])
    spout_parts = spout(spout_cf, tube_depth=0.3, run_height=0.25, outlet_height=0.2, has_outlet=False)
    return deck + handles + spout_parts
