from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Kitchen faucet with the lever on the left.
    deck_cf = group_parts(parts_in_shape, [0, 1])
    deck = base_plate(deck_cf, num_mounts=1, plate_height=0.4, mount_width=0.7, mount_depth=0.7)
    spout_cf = group_parts(parts_in_shape, [2, 3, 4])
    spout_parts = spout(spout_cf, tube_depth=0.15, run_height=0.1, outlet_height=0.25, has_outlet=True)
    lever_cf = group_parts(parts_in_shape, [5, 6])
    lever = single_lever(lever_cf, lever_length=0.6, lever_height=0.3, lever_width=0.4, direction="left")
    return deck + spout_parts + lever
