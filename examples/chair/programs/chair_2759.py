from library import *


def program() -> List[Part]:
    # chair_2759: ladder-back chair on four legs with box stretchers, three back rungs
    # frames in the normalised coordinates of shapes/chair_2759.json
    base_cf = CoordFrame(0.659, 0.655, 0.666, 0.001, -0.543, 0.03)
    base = four_leg_base(base_cf, leg_width=0.08, leg_depth=0.11, stretcher_style="box",
                         stretcher_height=0.26, stretcher_thickness=0.06)
    back_cf = CoordFrame(0.662, 0.978, 0.114, -0.001, 0.382, -0.305)
    back = ladder_back(back_cf, num_rungs=3, post_width=0.07, rung_height=0.11, rung_depth=0.29,
                       bottom_gap=0.19)
    seat_board = make_part("seat_surface", 0.662, 0.117, 0.66, 0.001, -0.162, 0.026)
    return base + back + [seat_board]
