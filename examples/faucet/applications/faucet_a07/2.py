from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wall faucet; three pipes come out of the plate.
    mount_cf = group_parts(parts_in_shape, [0, 1, 2])
    mount = wall_mount(mount_cf, num_supports=3, plate_depth=0.17, support_size=0.3)
    handles_cf = group_parts(parts_in_shape, [3, 4])
    handles = handle_pair(handles_cf, handle_width=0.29, handle_style="knob", stem_height=0.5)
    spout_cf = group_parts(parts_in_shape, [5, 6, 7])
    spout_parts = spout(spout_cf, tube_depth=0.15, run_height=0.4, outlet_height=0.3, has_outlet=True)
    return mount + handles + spout_parts
