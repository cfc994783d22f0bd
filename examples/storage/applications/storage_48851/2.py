from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # The left side is twice as deep as the rest and the back sits inside the box; no function fits, explicit parts.
    return [
        make_part("frame_panel", 1.306, 0.068, 0.202, 0.013, -0.687, 0.091),
        make_part("frame_panel", 0.193, 1.443, 0.394, -0.466, 0.0, 0.0),
        make_part("frame_panel", 0.12, 1.443, 0.201, 0.492, 0.0, 0.092),
        make_part("frame_panel", 1.306, 1.433, 0.139, 0.013, 0.004, -0.079),
        make_part("shelf", 1.293, 0.091, 0.201, -0.02, -0.358, 0.092),
        make_part("frame_panel", 1.306, 0.068, 0.202, 0.013, 0.687, 0.091),
        make_part("shelf", 1.293, 0.091, 0.201, -0.02, -0.016, 0.092),
        make_part("shelf", 1.293, 0.091, 0.201, -0.02, 0.328, 0.092),
    ]
