from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Waterfall basin mixer (deck, spout without outlet, side lever).
    deck = base_plate(group_parts(parts_in_shape, [0, 1]), num_mounts=1, plate_height=0.5, mount_width=0.63, mount_depth=0.6)
    spout_parts = spout(group_parts(parts_in_shape, [2, 3]), tube_depth=0.3, run_height=0.15, outlet_height=0.3, has_outlet=False)
    lever = single_lever(group_parts(parts_in_shape, [4, 5]), lever_length=0.55, lever_height=0.3, lever_width=0.5, direction="right")
    return deck + spout_parts + lever
