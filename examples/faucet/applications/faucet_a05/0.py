from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Two-handle faucet with block knobs and a spout between them, on a three-collar deck.
    parts = []
    parts += base_plate(group_parts(parts_in_shape, [0, 1, 2, 3]), num_mounts=3, plate_height=0.4, mount_width=0.5, mount_depth=0.6)
    parts += handle_pair(group_parts(parts_in_shape, [4, 5]), handle_width=0.24, handle_style="knob", stem_height=0.5)
    parts += spout(group_parts(parts_in_shape, [6, 7, 8]), tube_depth=0.3, run_height=0.22, outlet_height=0.2, has_outlet=True)
    return parts
