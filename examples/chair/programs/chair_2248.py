from library import *


def program() -> List[Part]:
    # chair_2248: sled chair; runners and uprights, the seat-frame bars as the seat's side rails
    # frames in the normalised coordinates of shapes/chair_2248.json
    base_cf = CoordFrame(0.873, 0.529, 0.792, -0.001, -0.52, 0.044)
    base = sled_base(base_cf, runner_height=0.08, rail_width=0.05, upright_depth=0.08,
                     upright_style="front_back", has_top_rails=False)
    seat_cf = CoordFrame(0.883, 0.124, 0.836, 0.0, -0.226, 0.014)
    seat_parts = seat(seat_cf, surface_thickness=0.55, support_style="side_rails", rail_width=0.07)
    back = make_part("back_surface", 0.873, 0.969, 0.088, -0.002, 0.3, -0.395)
    return base + seat_parts + [back]
