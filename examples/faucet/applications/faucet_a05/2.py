from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Handles grouped with the middle collar of the deck (it looks like a connecting bar).
    deck = base_plate(group_parts(parts_in_shape, [0, 1, 2]), num_mounts=2, plate_height=0.4, mount_width=0.5, mount_depth=0.6)
    handles = handle_pair(group_parts(parts_in_shape, [3, 4, 5]), handle_width=0.24, handle_style="knob", stem_height=0.5)
    spout_parts = spout(group_parts(parts_in_shape, [6, 7, 8]), tube_depth=0.3, run_height=0.22, outlet_height=0.2, has_outlet=True)
    return deck + handles + spout_parts
