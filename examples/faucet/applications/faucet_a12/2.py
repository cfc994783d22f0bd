from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Bridge faucet; the bridge belongs to the handle assembly.
    parts = []
    parts += base_plate(group_parts(parts_in_shape, [0, 1, 2]), num_mounts=2, plate_height=0.5, mount_width=0.3, mount_depth=0.6)
    parts += handle_pair(group_parts(parts_in_shape, [3, 4, 5, 6, 7]), handle_width=0.25, handle_style="cross", stem_height=0.55)
    parts += spout(group_parts(parts_in_shape, [8, 9, 10]), tube_depth=0.09, run_height=0.1, outlet_height=0.25, has_outlet=True)
    return parts
