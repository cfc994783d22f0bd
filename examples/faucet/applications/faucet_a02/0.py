from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Waterfall mixer: flat spout with no outlet, lever on top sticking out to the right.
    parts = []
    parts += base_plate(group_parts(parts_in_shape, [0, 1]), num_mounts=1, plate_height=0.5, mount_width=0.7, mount_depth=0.6)
    parts += spout(group_parts(parts_in_shape, [2, 3]), tube_depth=0.3, run_height=0.15, outlet_height=0.3, has_outlet=False)
    parts += single_lever(group_parts(parts_in_shape, [4, 5]), lever_length=0.5, lever_height=0.35, lever_width=0.5, direction="right")
    return parts
