from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wall faucet with two knobs.
    parts = []
    parts += wall_mount(group_parts(parts_in_shape, [0, 1, 2]), num_supports=2, plate_depth=0.17, support_size=0.36)
    parts += handle_pair(group_parts(parts_in_shape, [3, 4]), handle_width=0.29, handle_style="knob", stem_height=0.5)
    parts += spout(group_parts(parts_in_shape, [5, 6, 7]), tube_depth=0.2, run_height=0.4, outlet_height=0.3, has_outlet=True)
    return parts
