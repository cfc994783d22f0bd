from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wall-mounted faucet: wall plate with two inlet supports, a knob on the front of each, wall spout in the middle.
    mount = wall_mount(group_parts(parts_in_shape, [0, 1, 2]), num_supports=2, plate_depth=0.17, support_size=0.3)
    handles = handle_pair(group_parts(parts_in_shape, [3, 4]), handle_width=0.29, handle_style="knob", stem_height=0.5)
    spout_parts = spout(group_parts(parts_in_shape, [5, 6, 7]), tube_depth=0.15, run_height=0.4, outlet_height=0.3, has_outlet=True)
    return mount + handles + spout_parts
