from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Widespread basin faucet.
    deck_cf = group_parts(parts_in_shape, [0, 1, 2, 3])
    deck = base_plate(deck_cf, num_mounts=3, plate_height=0.5, mount_width=0.5, mount_depth=0.7)
    handles_cf = group_parts(parts_in_shape, [4, 5, 6, 7])
    handles = handle_pair(handles_cf, handle_width=0.28, handle_style="cross", stem_height=0.54)
    spout_cf = group_parts(parts_in_shape, [8, 9, 10])
    spout_parts = spout(spout_cf, tube_depth=0.26, run_height=0.24, outlet_height=0.15, has_outlet=True)
    return deck + handles + spout_parts
