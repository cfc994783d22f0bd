from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Round pedestal table: thin floor disc and a slender column, no plate.
    pedestal_cf = group_parts(parts_in_shape, [1, 2])
    pedestal = pedestal_base(pedestal_cf, foot_style="slab", foot_height=0.04, column_width=0.15, has_top_plate=False)
    top = make_part("top_surface", 1.079, 0.057, 1.079, 0.0, 0.618, 0.0)
    return pedestal + [top]
