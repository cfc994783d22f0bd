from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Four thick legs, seat board on a thin support slab, spindle back kept as boxes.
    legs = four_leg_base(group_parts(parts_in_shape, [0, 1, 2, 3]), leg_width=0.18, leg_depth=0.2, stretcher_style="none")
    seat_parts = seat(group_parts(parts_in_shape, [4, 5]), surface_thickness=0.57, support_style="slab")
    crest = make_part("back_surface", 0.824, 0.189, 0.318, 0.0, 0.727, -0.236)
    spindles = [make_part("back_surface", 0.054, 0.647, 0.054, -0.261, 0.313, -0.21), make_part("back_surface", 0.054, 0.647, 0.054, -0.135, 0.313, -0.21), make_part("back_surface", 0.054, 0.647, 0.054, -0.008, 0.313, -0.21), make_part("back_surface", 0.054, 0.647, 0.054, 0.117, 0.313, -0.21), make_part("back_surface", 0.054, 0.647, 0.054, 0.243, 0.313, -0.21)]
    return legs + seat_parts + [crest] + spindles
