from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wall-mounted faucet with two cross handles on the inlet supports and a long wall spout.
    parts = []
    parts += wall_mount(group_parts(parts_in_shape, [0, 1, 2]), num_supports=2, plate_depth=0.2, support_size=0.25)
    parts += handle_pair(group_parts(parts_in_shape, [3, 4, 5, 6]), handle_width=0.27, handle_style="cross", stem_height=0.5)
    parts += spout(group_parts(parts_in_shape, [7, 8, 9]), tube_depth=0.12, run_height=0.35, outlet_height=0.3, has_outlet=True)
    return parts
