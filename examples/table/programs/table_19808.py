from library import *


def program() -> List[Part]:
    # table_19808: Long console table: four thin legs with shallow aprons under the top and a box of stretchers low down.
    # frames in the normalised coordinates of shapes/table_19808.json
    base_cf = CoordFrame(1.6526, 1.0445, 0.4198, 0.0, -0.0004, 0.0)
    base = four_leg_base_with_aprons(base_cf, leg_width=0.02, leg_depth=0.09, apron_height=0.05, stretcher_style="box", stretcher_height=0.21)
    top = make_part("top_surface", 1.643, 0.028, 0.41, 0.002, 0.509, 0.002)
    return base + [top]
