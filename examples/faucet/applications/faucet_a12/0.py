from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Bridge kitchen faucet: two collars, two cross handles joined by a horizontal bridge, spout on the bridge.
    deck_cf = group_parts(parts_in_shape, [0, 1, 2])
    deck = base_plate(deck_cf, num_mounts=2, plate_height=0.5, mount_width=0.3, mount_depth=0.6)
    handles_cf = group_parts(parts_in_shape, [3, 4, 5, 6])
    handles = handle_pair(handles_cf, handle_width=0.25, handle_style="cross", stem_height=0.55)
    bridge = make_part("horizontal_support", 0.546, 0.068, 0.082, 0.0, -0.421, -0.349)
    spout_cf = group_parts(parts_in_shape, [8, 9, 10])
    spout_parts = spout(spout_cf, tube_depth=0.09, run_height=0.1, outlet_height=0.25, has_outlet=True)
    return deck + handles + [bridge] + spout_parts
