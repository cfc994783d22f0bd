from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two-handle faucet.
    deck = base_plate(group_parts(parts_in_shape, [0, 1, 2, 3]), num_mounts=3, plate_height=0.5, mount_width=0.4, mount_depth=0.5)
    handles = handle_pair(group_parts(parts_in_shape, [4, 5, 6, 7]), handle_width=0.24, handle_style="cross", stem_height=0.5)
    spout_parts = spout(group_parts(parts_in_shape, [8, 9]), tube_depth=0.3, run_height=0.25, outlet_height=0.2, has_outlet=True)
    return deck + handles + spout_parts
