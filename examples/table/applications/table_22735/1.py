from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Pedestal whose plate is the table top itself.
    pedestal_cf = group_parts(parts_in_shape, [0, 1, 2])
    pedestal = pedestal_base(pedestal_cf, foot_style="slab", foot_height=0.04, column_width=0.12, has_top_plate=True, plate_width=1.0)
    return pedestal
