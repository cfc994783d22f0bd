from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # The whole table is one pedestal: the top acts as the plate.
    pedestal_cf = group_parts(parts_in_shape, [0, 1, 2, 3])
    pedestal = pedestal_base(pedestal_cf, foot_style="slab", foot_height=0.06, column_width=0.3, has_top_plate=True, plate_width=1.0)
    return pedestal
