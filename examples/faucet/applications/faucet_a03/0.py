from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Deck with two collars: spout on the left collar, a separate lever handle on the right one, lever pointing front.
    deck_cf = group_parts(parts_in_shape, [0, 1, 2])
    deck = base_plate(deck_cf, num_mounts=2, plate_height=0.5, mount_width=0.5, mount_depth=0.6)
    spout_cf = group_parts(parts_in_shape, [3, 4, 5])
    spout_parts = spout(spout_cf, tube_depth=0.24, run_height=0.2, outlet_height=0.2, has_outlet=True)
    lever_cf = group_parts(parts_in_shape, [6, 7])
    lever = single_lever(lever_cf, lever_length=0.6, lever_height=0.2, lever_width=0.35, direction="front")
    return deck + spout_parts + lever
