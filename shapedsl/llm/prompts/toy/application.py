# A bed; its parts: 0: mattress (0.0, -0.2, 0.1) size (0.8, 0.3, 1.6), 1-4: leg,
# 5: headboard panel, 6: headboard cap, 7: pillow (0.0, 0.0, -0.5) size (0.5, 0.1, 0.2)
from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    base = bed_base(group_parts(parts_in_shape, [0, 1, 2, 3, 4]), num_legs=4, frame_height=0.6, leg_width=0.08)
    pillow = make_part("pillow", 0.5, 0.1, 0.2, 0.0, 0.0, -0.5)
    return base + headboard(group_parts(parts_in_shape, [5, 6]), style="panel") + [pillow]
