from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Kitchen faucet: two collars on the deck, tall spout on the left one, lever on the right one pointing back.
    parts = []
    parts += base_plate(group_parts(parts_in_shape, [0, 1, 2]), num_mounts=2, plate_height=0.45, mount_width=0.55, mount_depth=0.65)
    parts += spout(group_parts(parts_in_shape, [3, 4, 5]), tube_depth=0.14, run_height=0.1, outlet_height=0.3, has_outlet=True)
    parts += single_lever(group_parts(parts_in_shape, [6, 7]), lever_length=0.55, lever_height=0.25, lever_width=0.5, direction="back")
    return parts
