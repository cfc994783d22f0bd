from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Basin mixer, lever pointing towards the user.
    deck_cf = group_parts(parts_in_shape, [0, 1])
    deck = base_plate(deck_cf, num_mounts=1, plate_height=0.4, mount_width=0.6, mount_depth=0.5)
    spout_cf = group_parts(parts_in_shape, [2, 3, 4])
    spout_parts = spout(spout_cf, tube_depth=0.25, run_height=0.2, outlet_height=0.15, has_outlet=True)
    lever_cf = group_parts(parts_in_shape, [5, 6])
    lever = single_lever(lever_cf, lever_length=0.5, lever_height=0.3, lever_width=0.5, direction="front")
    return deck + spout_parts + lever
