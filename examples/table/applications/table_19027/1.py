from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pedestal base with a top plate; the top is a separate slab.
    pedestal_cf = group_parts(parts_in_shape, [1, 2, 3])
    pedestal = pedestal_base(pedestal_cf, foot_style="slab", foot_height=0.08, column_width=0.25, has_top_plate=True, plate_width=0.6)
    top = make_part("top_surface", 1.106, 0.018, 1.3, 0.0, 0.512, 0.0)
    return pedestal + [top]
