from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Basin faucet with side lever.
    deck = base_plate(group_parts(parts_in_shape, [0, 1, 2]), num_mounts=2, plate_height=0.5, mount_width=0.5, mount_depth=0.6)
    spout_parts = spout(group_parts(parts_in_shape, [3, 4, 5]), tube_depth=0.24, run_height=0.2, outlet_height=0.2, has_outlet=True)
    lever = single_lever(group_parts(parts_in_shape, [6, 7]), lever_length=0.6, lever_height=0.2, lever_width=0.35, direction="back")
    return deck + spout_parts + lever
