from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Kitchen faucet, gooseneck spout.
    parts = []
    parts += base_plate(group_parts(parts_in_shape, [0, 1]), num_mounts=1, plate_height=0.4, mount_width=0.7, mount_depth=0.7)
    parts += spout(group_parts(parts_in_shape, [2, 3, 4]), tube_depth=0.15, run_height=0.1, outlet_height=0.28, has_outlet=True)
    parts += single_lever(group_parts(parts_in_shape, [5, 6]), lever_length=0.6, lever_height=0.3, lever_width=0.48, direction="right")
    return parts
