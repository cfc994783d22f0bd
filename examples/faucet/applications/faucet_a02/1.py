from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Mixer with a flat spout.
    deck_cf = group_parts(parts_in_shape, [0, 1])
    deck = base_plate(deck_cf, num_mounts=1, plate_height=0.5, mount_width=0.7, mount_depth=0.6)
    spout_cf = group_parts(parts_in_shape, [2, 3])
    spout_parts = spout(spout_cf, tube_depth=0.3, run_height=0.15, outlet_height=0.3, has_outlet=True)
    lever_cf = group_parts(parts_in_shape, [4, 5])
    lever = single_lever(lever_cf, lever_length=0.5, lever_height=0.35, lever_width=0.5, direction="right")
    return deck + spout_parts + lever
