from library import *


def program() -> List[Part]:
    # table_19027: Pedestal table: a square slab foot, a thick central column and a plate carrying the top.
    # frames in the normalised coordinates of shapes/table_19027.json
    pedestal_cf = CoordFrame(0.7227, 1.0425, 0.7019, -0.0169, 0.0, -0.0221)
    pedestal = pedestal_base(pedestal_cf, foot_style="slab", foot_height=0.09, column_width=0.44, has_top_plate=True, plate_width=1.0)
    top = make_part("top_surface", 1.106, 0.018, 1.3, 0.0, 0.512, 0.0)
    return pedestal + [top]
