from library import *


def program() -> List[Part]:
    # chair_40809: four legs, a back panel between two back-frame posts
    # frames in the normalised coordinates of shapes/chair_40809.json
    legs_cf = CoordFrame(0.777, 0.658, 0.798, -0.008, -0.491, 0.036)
    legs = four_leg_base(legs_cf, leg_width=0.11, leg_depth=0.12, stretcher_style="none")
    back_cf = CoordFrame(0.784, 0.869, 0.166, -0.004, 0.385, -0.351)
    back = panel_back_with_frame(back_cf, post_width=0.07, panel_height=0.98, panel_depth=0.67)
    seat_board = make_part("seat_surface", 0.792, 0.156, 0.869, 0.0, -0.1, 0.0)
    return legs + back + [seat_board]
