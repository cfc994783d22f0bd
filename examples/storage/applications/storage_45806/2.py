from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Left side covers only the front half and the back wraps round it: no function fits, explicit parts.
    return [
        make_part("frame_panel", 1.001, 0.077, 0.556, 0.0, -0.713, 0.003),
        make_part("frame_panel", 0.107, 1.495, 0.261, -0.544, 0.003, 0.152),
        make_part("frame_panel", 0.107, 1.485, 0.563, 0.544, 0.009, 0.0),
        make_part("frame_panel", 1.094, 1.456, 0.304, -0.048, 0.022, -0.131),
        make_part("shelf", 0.984, 0.11, 0.257, 0.0, -0.347, 0.153),
        make_part("frame_panel", 1.001, 0.077, 0.556, 0.0, 0.712, 0.003),
        make_part("shelf", 0.984, 0.11, 0.257, 0.0, 0.033, 0.153),
        make_part("shelf", 0.984, 0.11, 0.257, 0.0, 0.413, 0.153),
    ]
