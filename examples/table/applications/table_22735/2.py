from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cross-shaped foot under a central column.
    pedestal = pedestal_base(group_parts(parts_in_shape, [1, 2]), foot_style="cross", foot_height=0.04, column_width=0.12, has_top_plate=False)
    top = make_part("top_surface", 1.079, 0.057, 1.079, 0.0, 0.618, 0.0)
    return pedestal + [top]
