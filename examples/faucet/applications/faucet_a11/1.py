from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Kitchen faucet.
    deck_cf = group_parts(parts_in_shape, [0, 1, 2])
    deck = base_plate(deck_cf, num_mounts=2, plate_height=0.45, mount_width=0.55, mount_depth=0.65)
    spout_cf = group_parts(parts_in_shape, [3, 4, 5])
    spout_parts = spout(spout_cf, tube_depth=0.14, run_height=0.2, outlet_height=0.15, has_outlet=True)
    lever_cf = group_parts(parts_in_shape, [6, 7])
    lever = single_lever(lever_cf, lever_length=0.33, lever_height=0.25, lever_width=0.5, direction="back")
    return deck + spout_parts + lever
