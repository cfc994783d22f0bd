from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wall faucet with two knobs.
    mount_cf = group_parts(parts_in_shape, [0, 1, 2])
    mount = wall_mount(mount_cf, num_supports=2, plate_depth=0.2, support_size=0.25)
    handles_cf = group_parts(parts_in_shape, [3, 4, 5, 6])
    handles = handle_pair(handles_cf, handle_width=0.27, handle_style="knob", stem_height=0.5)
    spout_cf = group_parts(parts_in_shape, [7, 8, 9])
    spout_parts = spout(spout_cf, tube_depth=0.12, run_height=0.35, outlet_height=0.3, has_outlet=True)
    return mount + handles + spout_parts
