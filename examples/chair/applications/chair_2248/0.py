from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Sled chair: two floor runners, four uprights and the two seat-frame bars on top of them.
    base = sled_base(group_parts(parts_in_shape, [2, 3, 4, 5, 6, 7, 8, 9]), runner_height=0.08, rail_width=0.06, upright_depth=0.08,
                     upright_style="front_back", has_top_rails=True)
    seat_panel = make_part("seat_surface", 0.873, 0.069, 0.836, -0.002, -0.199, 0.014)
    back_panel = make_part("back_surface", 0.873, 0.969, 0.088, -0.002, 0.3, -0.395)
    return base + [seat_panel, back_panel]
