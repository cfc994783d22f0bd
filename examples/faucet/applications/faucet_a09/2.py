from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Wall mixer.
    parts = []
    parts += wall_mount(group_parts(parts_in_shape, [0, 1]), num_supports=1, plate_depth=0.18, support_size=0.3)
    parts += single_lever(group_parts(parts_in_shape, [2, 3]), lever_length=0.5, lever_height=0.25, lever_width=0.4, direction="front")
    parts += spout(group_parts(parts_in_shape, [4, 5, 6]), tube_depth=0.15, run_height=0.36, outlet_height=0.35, has_outlet=True)
    return parts
