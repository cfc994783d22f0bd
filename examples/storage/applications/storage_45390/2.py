from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Base block with one side and front board, carcass without a full top: no function fits; explicit parts.
    parts = []
    parts.append(make_part("base_panel", 0.833, 0.17, 0.861, -0.025, -0.627, -0.112))
    parts.append(make_part("base_panel", 0.835, 0.169, 0.027, -0.024, -0.627, 0.312))
    parts.append(make_part("base_panel", 0.053, 0.171, 0.861, 0.416, -0.628, -0.112))
    parts.append(make_part("frame_panel", 0.804, 0.03, 0.981, -0.011, -0.53, -0.05))
    parts.append(make_part("frame_panel", 0.03, 1.26, 0.981, -0.428, 0.084, -0.05))
    parts.append(make_part("frame_bar", 0.804, 0.166, 0.021, -0.011, 0.6, -0.529))
    parts.append(make_part("frame_bar", 0.804, 0.03, 0.166, -0.011, 0.698, -0.457))
    parts.append(make_part("frame_bar", 0.804, 0.268, 0.03, -0.011, 0.58, 0.424))
    parts.append(make_part("door", 0.861, 1.248, 0.103, -0.011, 0.09, 0.491))
    parts.append(make_part("frame_panel", 0.03, 1.26, 0.981, 0.408, 0.084, -0.05))
    return parts
