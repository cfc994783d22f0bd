from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pedestal table: slab foot, central column and a plate under the top.
    pedestal = pedestal_base(group_parts(parts_in_shape, [1, 2, 3]), foot_style="slab", foot_height=0.09, column_width=0.44, has_top_plate=True, plate_width=1.0)
    top = make_part("top_surface", 1.106, 0.018, 1.3, 0.0, 0.512, 0.0)
    return pedestal + [top]
