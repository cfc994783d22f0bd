from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Single-lever basin mixer: deck plate with a collar, spout (riser, run, outlet), lever on top of the riser pointing back.
    deck = base_plate(group_parts(parts_in_shape, [0, 1]), num_mounts=1, plate_height=0.4, mount_width=0.6, mount_depth=0.5)
    spout_parts = spout(group_parts(parts_in_shape, [2, 3, 4]), tube_depth=0.25, run_height=0.2, outlet_height=0.15, has_outlet=True)
    lever = single_lever(group_parts(parts_in_shape, [5, 6]), lever_length=0.5, lever_height=0.3, lever_width=0.5, direction="back")
    return deck + spout_parts + lever
