from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # The carcass has a shallow top strip and the plinth only one side board, so no function fits; explicit parts.
    return [
        make_part("base_panel", 0.862, 0.011, 0.856, -0.008, -0.711, -0.109),
        make_part("base_panel", 0.856, 0.155, 0.013, 0.005, -0.624, -0.54),
        make_part("base_panel", 0.868, 0.162, 0.014, -0.005, -0.625, 0.314),
        make_part("base_panel", 0.017, 0.163, 0.86, 0.43, -0.625, -0.111),
        make_part("frame_panel", 0.806, 0.03, 0.982, -0.002, -0.529, -0.049),
        make_part("frame_panel", 0.03, 1.262, 0.982, -0.421, 0.086, -0.049),
        make_part("frame_panel", 0.806, 0.03, 0.165, -0.002, 0.701, -0.456),
        make_part("frame_panel", 0.806, 1.199, 0.026, -0.002, 0.118, -0.527),
        make_part("frame_bar", 0.806, 0.268, 0.03, -0.002, 0.582, 0.427),
        make_part("door", 0.863, 1.25, 0.103, -0.002, 0.092, 0.494),
        make_part("frame_panel", 0.03, 1.262, 0.982, 0.417, 0.086, -0.049),
    ]
