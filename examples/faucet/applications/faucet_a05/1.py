from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two knobs + spout + deck.
    deck_cf = group_parts(parts_in_shape, [0, 1, 2, 3])
    deck = base_plate(deck_cf, num_mounts=3, plate_height=0.48, mount_width=0.5, mount_depth=0.6)
    handles_cf = group_parts(parts_in_shape, [4, 5])
    handles = handle_pair(handles_cf, handle_width=0.24, handle_style="knob", stem_height=0.5)
    spout_cf = group_parts(parts_in_shape, [6, 7, 8])
    spout_parts = spout(spout_cf, tube_depth=0.3, run_height=0.22, outlet_height=0.16, has_outlet=True)
    return deck + handles + spout_parts
