from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pull-down faucet.
    parts = []
    parts += base_plate(group_parts(parts_in_shape, [0, 1]), num_mounts=1, plate_height=0.35, mount_width=0.6, mount_depth=0.6)
    parts += spout(group_parts(parts_in_shape, [2, 3, 4]), tube_depth=0.2, run_height=0.12, outlet_height=0.41, has_outlet=True)
    parts += single_lever(group_parts(parts_in_shape, [5, 6]), lever_length=0.65, lever_height=0.36, lever_width=0.45, direction="left")
    return parts
